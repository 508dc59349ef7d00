// Starting populations: from a seed with the settings of NewPopulation, or from
// one to five saved dancers, each checked against the first; every refusal of
// a file names it (dancers count from 1 in messages).
#include "breeding/new_population.hpp"

#include "breeding/dancers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "formats/input_kinds.hpp"
#include "sample_dancers.hpp"
#include "song/hearing_json.hpp"

namespace dancevo::breeding {
namespace {

using testing::other_body_text;
using testing::sample_text;

// The InputError's file and problem as "file: problem", or a failure.
template <typename Make>
std::string refusal(Make make) {
  try {
    make();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(NewPopulation, FromASeedWithItsKindAndHearing) {
  audio::HearingParams hearing = audio::paper_preset();
  hearing.alpha = 0.3;
  const auto audio = new_population({.seed = 7, .kind = InputKind::audio, .hearing = hearing});
  EXPECT_EQ(audio.population.kind(), InputKind::audio);
  EXPECT_EQ(audio.population.shape(), formats::dancer_shape(InputKind::audio));
  EXPECT_EQ(audio.hearing, song::hearing_to_json(hearing));
  EXPECT_EQ(audio.population.dancer(0).genome.connections.size(), 578u);
  // MIDI is heard as it is: a MIDI population stores no hearing.
  const auto midi = new_population({.seed = 7, .kind = InputKind::midi});
  EXPECT_EQ(midi.population.shape(), formats::dancer_shape(InputKind::midi));
  EXPECT_EQ(midi.hearing, nlohmann::json::object());
  // New populations dance the musical model, grounded, unless told otherwise.
  EXPECT_EQ(audio.motion, motion::default_motion());
  EXPECT_EQ(new_population({.seed = 7, .motion = motion::Motion{}}).motion, motion::Motion{});
  // The same seed, the same dancers; another seed, others.
  EXPECT_EQ(new_population({.seed = 7}).population, new_population({.seed = 7}).population);
  EXPECT_FALSE(new_population({.seed = 8}).population == new_population({.seed = 7}).population);
}

TEST(NewPopulation, RefusesHearingOrMotionOutOfRange) {
  audio::HearingParams hearing = audio::musical_preset();
  hearing.history = 0;
  EXPECT_THROW(new_population({.seed = 1, .hearing = hearing}), std::invalid_argument);
  motion::Motion motion = motion::default_motion();
  motion.musical.accent_floor = -1.0;
  EXPECT_THROW(new_population({.seed = 1, .motion = motion}), std::invalid_argument);
}

TEST(PopulationFromDancers, FoundersFillTheFirstSlotsAndBringTheirHearing) {
  const std::string a = sample_text(InputKind::audio, 1);
  const std::string b = sample_text(InputKind::audio, 2);
  const std::vector<DancerText> dancers{{a, "a.json"}, {b, "b.json"}};
  const auto file = population_from_dancers(dancers, 9);
  EXPECT_EQ(file.population.kind(), InputKind::audio);
  EXPECT_EQ(file.population.current().breeding, neat::Breeding::founders);
  EXPECT_TRUE(file.population.dancer(0).parents.empty());
  EXPECT_TRUE(file.population.dancer(1).parents.empty());
  EXPECT_EQ(file.population.dancer(2).parents, (std::vector<neat::SlotRef>{{0, 0}}));
  EXPECT_EQ(file.hearing, formats::parse_dancer(a).hearing);
  EXPECT_EQ(file.motion, formats::parse_dancer(a).motion);  // they keep dancing as they were bred
  EXPECT_EQ(population_from_dancers(dancers, 9).population, file.population);
}

TEST(PopulationFromDancers, FoundersMustMoveAlike) {
  const auto population = new_population({.seed = 4});
  const std::string musical = formats::format_dancer(dancer_file_of(population, 0, "m"));
  const std::string paper = sample_text(InputKind::audio, 2);
  const std::vector<DancerText> dancers{{musical, "m.json"}, {paper, "p.json"}};
  EXPECT_EQ(refusal([&] { population_from_dancers(dancers, 1); }),
            "p.json: this dancer moves with the paper model, but dancer 1 (m.json) moves with the "
            "musical model, grounded (start a new population from it to keep its dance)");
  EXPECT_EQ(population_from_dancers(std::span(dancers).first(1), 1).motion,
            motion::default_motion());
}

TEST(PopulationFromDancers, RefusesNoneAndMoreThanFive) {
  EXPECT_THROW(population_from_dancers({}, 1), std::invalid_argument);
  const std::string a = sample_text(InputKind::audio);
  const std::vector<DancerText> six(6, DancerText{a, "a.json"});
  try {
    population_from_dancers(six, 1);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "a population starts from 1 to 5 dancers, not 6");
  }
  EXPECT_NO_THROW(population_from_dancers(std::span(six).first(5), 1));
}

TEST(PopulationFromDancers, ADancerThatHearsAnotherKindNamesItsFileAndTheFirst) {
  const std::string audio = sample_text(InputKind::audio);
  const std::string midi = sample_text(InputKind::midi);
  const std::vector<DancerText> dancers{
      {audio, "/d/a.json"}, {audio, "/d/b.json"}, {midi, "/d/m.json"}};
  EXPECT_EQ(refusal([&] { population_from_dancers(dancers, 1); }),
            "/d/m.json: this dancer hears midi songs, but dancer 1 (/d/a.json) hears audio songs");
}

TEST(PopulationFromDancers, AWrongShapeFounderNamesItsFileAndBothShapes) {
  const std::string audio = sample_text(InputKind::audio);
  const std::string other = other_body_text(InputKind::audio, 20);
  EXPECT_EQ(
      refusal([&] {
        population_from_dancers(std::vector<DancerText>{{other, "q.json"}}, 1);
      }),
      "q.json: this dancer has 16 inputs and 20 outputs, but audio dancers have 16 and 34 (it "
      "was made for another body or another kind of song)");
  EXPECT_EQ(
      refusal([&] {
        population_from_dancers(std::vector<DancerText>{{audio, "a.json"}, {other, "q.json"}}, 1);
      }),
      "q.json: this dancer has 16 inputs and 20 outputs, but dancer 1 (a.json) has 16 and 34 "
      "(it was made for another body or another kind of song)");
}

TEST(PopulationFromDancers, ABrokenFileIsNamedAndNothingIsMade) {
  const std::string audio = sample_text(InputKind::audio);
  const std::vector<DancerText> dancers{{audio, "a.json"}, {"{\"format\": ", "cut.json"}};
  const std::string problem = refusal([&] { population_from_dancers(dancers, 1); });
  EXPECT_EQ(problem.rfind("cut.json: not JSON (line 1, column ", 0), 0u) << problem;
}

TEST(PopulationFromDancerFiles, ReadsTheFilesAndNamesOneThatCannotBeRead) {
  const auto folder = std::filesystem::temp_directory_path() / "dancevo_breeding_files_test";
  std::filesystem::create_directories(folder);
  const auto a = folder / "a.json";
  std::ofstream(a) << sample_text(InputKind::midi);
  const std::vector<std::filesystem::path> good{a, a};
  const auto file = population_from_dancer_files(good, 3);
  EXPECT_EQ(file.population.kind(), InputKind::midi);
  const std::string a_text = sample_text(InputKind::midi);
  EXPECT_EQ(
      file.population,
      population_from_dancers(std::vector<DancerText>{{a_text, a}, {a_text, a}}, 3).population);
  const std::vector<std::filesystem::path> missing{a, folder / "gone.json"};
  EXPECT_EQ(refusal([&] {
              population_from_dancer_files(missing, 3);
            }).rfind((folder / "gone.json").string() + ": cannot open: ", 0),
            0u);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dancevo::breeding
