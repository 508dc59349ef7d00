// A parts-mutation changes only the chosen parts: every other channel of every
// variant dances exactly as the parent's over a whole song, bit for bit, with
// either motion model (neat/mutation_scope.hpp, motion/body_parts.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dance/choreographer.hpp"
#include "formats/input_kinds.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace dancevo::dance {
namespace {

const std::filesystem::path kSamples =
    std::filesystem::path(DANCEVO_TEST_DATA) / ".." / ".." / "samples";

const song::Heard& demo_song() {
  static const song::Heard heard = song::listen(kSamples / "demo_dnb.wav");
  return heard;
}

// A population bred for a while, so that its dancers have hidden nodes and
// recurrent links between parts (a new link's source is any node).
neat::Population grown(std::uint64_t seed, int generations) {
  auto population =
      neat::Population::random(InputKind::audio, formats::dancer_shape(InputKind::audio), seed);
  for (int g = 0; g < generations; ++g) population.mutate(static_cast<std::size_t>(g) % 5, 0.5);
  return population;
}

class PartsMutation : public ::testing::TestWithParam<const char*> {};

TEST_P(PartsMutation, OtherPartsDanceExactlyAsTheParentOverAWholeSong) {
  const auto& map = motion::humanoid_34();
  const std::vector<std::size_t> chosen = motion::part_channels(map, GetParam());
  std::vector<bool> is_chosen(map.channels.size(), false);
  for (const std::size_t c : chosen) is_chosen[c] = true;
  const auto& heard = demo_song();
  Choreographer choreographer(map);
  std::size_t chosen_changed = 0, variants = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    auto population = grown(seed, 12);
    const std::size_t pick = seed % 5;
    const neat::Genome parent = population.dancer(pick).genome;
    const auto& next = population.mutate(pick, 1.0, chosen);
    for (const auto model : {motion::MotionModel::paper, motion::MotionModel::musical}) {
      const auto motion = motion::motion_with_defaults(model);
      const auto before = choreographer.perform(parent, heard.inputs, heard.rhythm, motion, 30.0);
      for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
        if (slot == pick) continue;
        const auto after = choreographer.perform(next.dancers[slot].genome, heard.inputs,
                                                 heard.rhythm, motion, 30.0);
        ASSERT_EQ(after.degrees.size(), before.degrees.size());
        bool changed = false;
        for (std::size_t k = 0; k < after.degrees.size(); ++k) {
          const std::size_t channel = k % after.channels;
          if (is_chosen[channel])
            changed = changed || after.degrees[k] != before.degrees[k];
          else
            ASSERT_EQ(after.degrees[k], before.degrees[k])
                << "seed " << seed << " slot " << slot << " channel " << map.channels[channel].name
                << " frame " << k / after.channels;
        }
        chosen_changed += changed ? 1 : 0;
        ++variants;
      }
    }
  }
  // The chosen part does change (a test that cannot fail would be no test).
  EXPECT_GE(chosen_changed, variants * 3 / 4);
}

INSTANTIATE_TEST_SUITE_P(EachPart, PartsMutation,
                         ::testing::Values("head", "torso", "arm.L", "arm.R", "leg.L", "leg.R",
                                           "arms", "legs", "arms,head"),
                         [](const auto& test) {
                           std::string name = test.param;
                           for (char& c : name)
                             if (c == '.' || c == ',') c = '_';
                           return name;
                         });

TEST(PartsMutationAll, EveryPartIsTheWholeBodyMutationExactly) {
  auto a = grown(4, 6);
  auto b = a;
  std::vector<std::size_t> all(34);
  for (std::size_t c = 0; c < all.size(); ++c) all[c] = c;
  a.mutate(2, 0.5);
  b.mutate(2, 0.5, all);
  EXPECT_EQ(a, b);
  EXPECT_THROW(b.mutate(2, 0.5, std::vector<std::size_t>{}), std::invalid_argument);
  EXPECT_THROW(b.mutate(2, 0.5, std::vector<std::size_t>{34}), std::out_of_range);
}

}  // namespace
}  // namespace dancevo::dance
