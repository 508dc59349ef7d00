// A graft by part names, as the command line and the add-on make it: the
// others take the pick's outputs of those parts (the humanoid's channels), and
// a part or a pick that does not exist is refused with nothing bred.
#include "breeding/graft.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "breeding/new_population.hpp"
#include "formats/population_file.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::breeding {
namespace {

TEST(Graft, TheNamedPartsAreTheHumanoidsChannels) {
  auto file = new_population({.seed = 5});
  auto by_channels = file;
  const auto& bred = graft(file, 2, "arms,head");
  EXPECT_EQ(bred.breeding, neat::Breeding::graft);
  EXPECT_EQ(bred.pick, 2u);
  by_channels.population.graft(2, motion::part_channels(motion::humanoid_34(), "arm.L,arm.R,head"));
  EXPECT_EQ(formats::format_population(file), formats::format_population(by_channels));
  EXPECT_EQ(file.population.current_index(), 1u);
}

TEST(Graft, AnUnknownPartOrPickBreedsNothing) {
  auto file = new_population({.seed = 5});
  const std::string before = formats::format_population(file);
  EXPECT_THROW(graft(file, 0, "tail"), std::invalid_argument);
  EXPECT_THROW(graft(file, 5, "arms"), std::out_of_range);
  EXPECT_EQ(formats::format_population(file), before);
}

}  // namespace
}  // namespace dancevo::breeding
