// One dancer into a population (it must fit) and out of it (with the
// population's hearing).
#include "breeding/dancers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "breeding/new_population.hpp"
#include "common/errors.hpp"
#include "sample_dancers.hpp"

namespace dancevo::breeding {
namespace {

using testing::other_body_text;
using testing::sample_text;

// The sample dancers dance the paper model, as every dancer file made before
// the musical model does: a population of paper dancers takes them.
const motion::Motion kPaper{};

TEST(LoadDancer, PutsAFittingDancerIntoTheSlotAsANewGeneration) {
  auto file = new_population({.seed = 2, .motion = kPaper});
  const std::string text = sample_text(InputKind::audio, 5);
  load_dancer(file, 3, {text, "d.json"});
  EXPECT_EQ(file.population.generation_count(), 2u);
  EXPECT_EQ(file.population.current().breeding, neat::Breeding::loaded);
  EXPECT_EQ(file.population.current().pick, 3u);
  EXPECT_EQ(file.population.dancer(3).genome.shape(), formats::dancer_shape(InputKind::audio));
}

TEST(LoadDancer, RefusesAnotherKindAnotherBodyAndABrokenFileNamingTheFile) {
  auto file = new_population({.seed = 2});
  const auto refused = [&](const std::string& text) -> std::string {
    try {
      load_dancer(file, 1, {text, "/d/x.json"});
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), std::filesystem::path("/d/x.json"));
      return error.problem();
    }
    ADD_FAILURE() << "loaded";
    return {};
  };
  EXPECT_EQ(refused(sample_text(InputKind::midi)),
            "this dancer hears midi songs, but the population hears audio songs");
  EXPECT_EQ(refused(other_body_text(InputKind::audio, 1)),
            "this dancer has 16 inputs and 1 outputs, but the population's dancers have 16 and 34 "
            "(it was made for another body or another kind of song)");
  EXPECT_EQ(refused("{}"), "missing field \"format\"");
  // A paper dancer in a population of musical, grounded dancers would dance
  // otherwise than it was bred to.
  EXPECT_EQ(refused(sample_text(InputKind::audio)),
            "this dancer moves with the paper model, but the population's dancers move with the "
            "musical model, grounded (start a new population from it to keep its dance)");
  // Nothing was bred from the refusals.
  EXPECT_EQ(file.population.generation_count(), 1u);
}

TEST(LoadDancer, RefusesASlotOutsideTheFive) {
  auto file = new_population({.seed = 2, .motion = kPaper});
  const std::string text = sample_text(InputKind::audio);
  EXPECT_THROW(load_dancer(file, 5, {text, "d.json"}), std::out_of_range);
  EXPECT_EQ(file.population.generation_count(), 1u);
}

TEST(DancerFileOf, CarriesTheGenomeAndThePopulationsHearing) {
  auto file = new_population({.seed = 6});
  file.population.mutate(4);
  const formats::DancerFile dancer = dancer_file_of(file, 2, "Twirl");
  EXPECT_EQ(dancer.genome, file.population.dancer(2).genome);
  EXPECT_EQ(dancer.hearing, file.hearing);
  EXPECT_EQ(dancer.motion, motion::default_motion());  // as the population moves
  EXPECT_EQ(dancer.metadata.name, "Twirl");
  EXPECT_EQ(dancer.metadata.parents, file.population.dancer(2).parents);
  // It reads back and fits the population it came from.
  const std::string text = formats::format_dancer(dancer);
  EXPECT_NO_THROW(read_dancer({text, "t.json"}, population_dancers(file)));
}

}  // namespace
}  // namespace dancevo::breeding
