// Variants worth looking at: the most-different choice on a distance matrix,
// and a mutate click that shows four of 24 candidates: the parent kept, parts
// left alone, the same seed giving the same population, the four more unlike
// each other than plain mutants.
#include "breeding/variants.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "breeding/mutate.hpp"
#include "breeding/new_population.hpp"
#include "dance/choreographer.hpp"
#include "measure/mutation_distance.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "neat/random.hpp"

namespace dancevo::breeding {
namespace {

// Points on a line, the parent at 0: distances |x_i - x_j|.
std::vector<double> line_distances(const std::vector<double>& candidates) {
  std::vector<double> points{0.0};
  points.insert(points.end(), candidates.begin(), candidates.end());
  std::vector<double> d;
  for (const double a : points)
    for (const double b : points) d.push_back(std::abs(a - b));
  return d;
}

TEST(MostDifferentVariants, SpreadsOutWithinReach) {
  // The 0.75 quantile of the distances to the parent is 6.25: 7 and 100 are
  // out of reach. Of 1..6, the four that with the parent (0) are farthest
  // apart in sum: 1, 2, 5 and 6.
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 100};
  EXPECT_EQ(most_different_variants(line_distances(x), x.size() + 1, 4, 0.75),
            (std::vector<std::size_t>{0, 1, 4, 5}));
  // Everything within reach: the outlier.
  EXPECT_EQ(most_different_variants(line_distances(x), x.size() + 1, 1, 1.0),
            (std::vector<std::size_t>{7}));
  // Two on opposite sides of the parent rather than two on one side.
  const std::vector<double> y{-3, 1, 2, 3, -1};
  EXPECT_EQ(most_different_variants(line_distances(y), y.size() + 1, 2, 1.0),
            (std::vector<std::size_t>{0, 3}));
}

TEST(MostDifferentVariants, CopiesOfTheParentOnlyWhenNothingElseIsLeft) {
  const std::vector<double> x{0, 2, 0, 1, 0};
  // Two candidates differ from the parent; the other two places go to copies.
  EXPECT_EQ(most_different_variants(line_distances(x), x.size() + 1, 4, 1.0),
            (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(MostDifferentVariants, RefusesWrongArguments) {
  const std::vector<double> x{1, 2, 3};
  EXPECT_THROW(most_different_variants(line_distances(x), 3, 2, 0.5), std::invalid_argument);
  EXPECT_THROW(most_different_variants(line_distances(x), 4, 4, 0.5), std::invalid_argument);
  EXPECT_THROW(most_different_variants(line_distances(x), 4, 2, 1.5), std::invalid_argument);
  EXPECT_THROW(most_different_variants(line_distances(x), 4, 0, 0.5), std::invalid_argument);
}

// 30 s of MIDI-shaped inputs that change every step.
InputMatrix made_up_song(std::size_t steps = 1300) {
  InputMatrix song;
  song.kind = InputKind::midi;
  song.names = {"beat", "measure", "position", "drums"};
  neat::Random random(11);
  for (std::size_t s = 0; s < steps * 4; ++s)
    song.values.push_back(static_cast<float>(random.uniform()));
  return song;
}

const motion::Motion kPaper = motion::motion_with_defaults(motion::MotionModel::paper);

formats::PopulationFile midi_population(std::uint64_t seed = 3) {
  return new_population({.seed = seed, .kind = InputKind::midi, .motion = kPaper});
}

TEST(MutateChoosing, FourCandidatesTakenInOrderAreAPlainMutate) {
  auto plain = midi_population().population;
  auto chosen = plain;
  plain.mutate(2, 0.5);
  const std::vector<neat::Population::Candidate> whole(4, {{}, 0.5});
  chosen.mutate_choosing(2, 0.5, whole, [](const neat::Genome&, auto) {
    return std::vector<std::size_t>{0, 1, 2, 3};
  });
  EXPECT_EQ(plain.state(), chosen.state());
}

TEST(MutateChoosing, RefusesTooFewCandidatesAndABadChoice) {
  auto population = midi_population().population;
  const auto none = [](const neat::Genome&, auto) { return std::vector<std::size_t>{}; };
  const std::vector<neat::Population::Candidate> three(3), eight(8);
  EXPECT_THROW(population.mutate_choosing(0, 0.5, three, none), std::invalid_argument);
  const auto first = [](const neat::Genome&, auto) { return std::vector<std::size_t>{0, 1, 2, 3}; };
  std::vector<neat::Population::Candidate> too_strong(8);
  too_strong[5].power = 1.2;
  EXPECT_THROW(population.mutate_choosing(0, 0.5, too_strong, first), std::invalid_argument);
  const auto twice = [](const neat::Genome&, auto) { return std::vector<std::size_t>{0, 1, 1, 2}; };
  EXPECT_THROW(population.mutate_choosing(0, 0.5, eight, twice), std::invalid_argument);
  const auto beyond = [](const neat::Genome&, auto) {
    return std::vector<std::size_t>{0, 1, 2, 8};
  };
  EXPECT_THROW(population.mutate_choosing(0, 0.5, eight, beyond), std::invalid_argument);
}

TEST(CandidatesOf, AWholeBodyClickTakesTurnsAtTheWholeBodyAndEachRegion) {
  const motion::ChannelMap& map = motion::humanoid_34();
  const auto candidates = candidates_of(0.5, {}, 9, true);
  ASSERT_EQ(candidates.size(), 9u);
  const std::vector<std::size_t> turns[] = {{},
                                            motion::part_channels(map, "torso,head"),
                                            motion::part_channels(map, "arms"),
                                            motion::part_channels(map, "legs")};
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    EXPECT_EQ(candidates[c].outputs, turns[c % 4]) << c;
    EXPECT_DOUBLE_EQ(candidates[c].power, c % 4 == 0 ? 0.5 : 0.5 * kRegionPowerFactor) << c;
    EXPECT_DOUBLE_EQ(candidates[c].whole_body_power, c % 4 == 0 ? 0.0 : 0.5 * kRegionWholeBodyShare)
        << c;
  }
  // Never beyond full power.
  EXPECT_DOUBLE_EQ(candidates_of(0.8, {}, 4, true)[1].power, 1.0);
}

TEST(CandidatesOf, ChosenPartsOrNoRegionsAreAllAlike) {
  const auto arms = motion::part_channels(motion::humanoid_34(), "arms");
  for (const auto& c : candidates_of(0.3, arms, 6, true)) {
    EXPECT_EQ(c.outputs, arms);
    EXPECT_DOUBLE_EQ(c.power, 0.3);
    EXPECT_EQ(c.whole_body_power, 0.0);
  }
  for (const auto& c : candidates_of(0.3, {}, 6, false)) {
    EXPECT_TRUE(c.outputs.empty());
    EXPECT_DOUBLE_EQ(c.power, 0.3);
    EXPECT_EQ(c.whole_body_power, 0.0);
  }
  EXPECT_TRUE(regions_of(motion::motion_with_defaults(motion::MotionModel::musical)));
  EXPECT_FALSE(regions_of(kPaper));
}

TEST(MutateChoosing, AnAccentChangesWeightsEverywhereAndStructureOnlyInItsOutputs) {
  const auto legs = motion::part_channels(motion::humanoid_34(), "legs");
  // Many picks and draws, so that structural mutations happen: each variant
  // keeps every link of the pick into a node outside the legs' scope (the
  // same link, enabled or not as it was), adds links and nodes only into the
  // scope, and has its weights changed outside it too.
  auto file = midi_population(6);
  const neat::Genome parent = file.population.current().dancers[0].genome;
  const neat::MutationScope scope = neat::scope_of_outputs(parent, legs);
  // A node the mutation added is in scope (it feeds only a node in scope).
  const auto in_scope = [&](neat::NodeId node) {
    return scope.allows(node) || std::none_of(parent.nodes.begin(), parent.nodes.end(),
                                              [&](const auto& n) { return n.id == node; });
  };
  std::size_t weights_outside_changed = 0, structure_changed = 0;
  for (int round = 0; round < 6; ++round) {
    file.population.go_to(0);
    const std::vector<neat::Population::Candidate> accents(4, {legs, 0.9, 0.45});
    const auto& generation =
        file.population.mutate_choosing(0, 0.5, accents, [](const neat::Genome&, auto) {
          return std::vector<std::size_t>{0, 1, 2, 3};
        });
    for (std::size_t slot = 1; slot < neat::kPopulationSize; ++slot) {
      const neat::Genome& variant = generation.dancers[slot].genome;
      structure_changed += variant.connections.size() != parent.connections.size();
      for (const auto& link : variant.connections) {
        const auto was =
            std::find_if(parent.connections.begin(), parent.connections.end(),
                         [&](const auto& c) { return c.innovation == link.innovation; });
        if (was == parent.connections.end()) {
          EXPECT_TRUE(in_scope(link.target)) << "a new link into " << link.target;
          continue;
        }
        if (!in_scope(link.target)) {
          EXPECT_EQ(link.enabled, was->enabled);
          weights_outside_changed += link.weight != was->weight;
        }
      }
      EXPECT_GE(variant.connections.size(), parent.connections.size());
    }
  }
  EXPECT_GT(weights_outside_changed, 0u);
  EXPECT_GT(structure_changed, 0u);
}

TEST(MutateChoosing, ARegionCandidateWithoutAnAccentChangesItsRegionAlone) {
  // (Danced by the paper model, which needs no rhythm: which channels a
  // mutation changes is the network's, whatever the model.)
  const InputMatrix song = made_up_song();
  auto file = midi_population(4);
  const motion::ChannelMap& map = motion::humanoid_34();
  const std::vector<std::size_t> regions[] = {motion::part_channels(map, "torso,head"),
                                              motion::part_channels(map, "arms"),
                                              motion::part_channels(map, "legs")};
  std::vector<neat::Population::Candidate> candidates;
  for (const auto& region : regions) candidates.push_back({region, 0.9, 0.0});
  candidates.push_back({{}, 0.5, 0.0});
  const auto& generation =
      file.population.mutate_choosing(2, 0.5, candidates, [](const neat::Genome&, auto) {
        return std::vector<std::size_t>{0, 1, 2, 3};
      });
  EXPECT_TRUE(generation.outputs.empty());  // candidates of different parts record none
  ASSERT_TRUE(generation.power);
  EXPECT_DOUBLE_EQ(*generation.power, 0.5);  // the click's
  dance::Choreographer choreographer(map);
  const auto parent =
      choreographer.perform(generation.dancers[2].genome, song, Rhythm{}, kPaper, 30);
  const std::size_t slots[] = {0, 1, 3, 4};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto variant =
        choreographer.perform(generation.dancers[slots[k]].genome, song, Rhythm{}, kPaper, 30);
    std::vector<bool> moved(parent.channels, false);
    for (std::size_t i = 0; i < parent.degrees.size(); ++i)
      if (parent.degrees[i] != variant.degrees[i]) moved[i % parent.channels] = true;
    std::vector<bool> region_moved;
    for (const auto& region : regions)
      region_moved.push_back(
          std::any_of(region.begin(), region.end(), [&](std::size_t c) { return moved[c]; }));
    const auto count = std::count(region_moved.begin(), region_moved.end(), true);
    if (k < 3) {
      EXPECT_TRUE(region_moved[k]) << "slot " << slots[k];
      EXPECT_EQ(count, 1) << "slot " << slots[k];
    } else {
      EXPECT_GT(count, 1) << "the whole-body variant";
    }
  }
}

TEST(MutateWorthLooking, KeepsTheParentAndIsReproducible) {
  const InputMatrix song = made_up_song();
  const auto clips = choice_clips(song, Rhythm{});
  auto a = midi_population(), b = midi_population();
  const auto& shown = mutate_worth_looking(a.population, 1, 0.5, {}, clips, kPaper);
  mutate_worth_looking(b.population, 1, 0.5, {}, clips, kPaper);
  EXPECT_EQ(a.population.state(), b.population.state());
  EXPECT_EQ(shown.dancers[1].genome, a.population.generation(0).dancers[1].genome);
  for (std::size_t slot : {0u, 2u, 3u, 4u}) {
    EXPECT_NE(shown.dancers[slot].genome, shown.dancers[1].genome);
    EXPECT_EQ(shown.dancers[slot].parents, (std::vector<neat::SlotRef>{{0, 1}}));
  }
  auto plain = midi_population();
  plain.population.mutate(1, 0.5);
  EXPECT_NE(plain.population.state(), a.population.state());  // 24 drawn, not 4
}

TEST(MutateWorthLooking, AChosenPartsMutationLeavesTheOtherPartsAlone) {
  const InputMatrix song = made_up_song();
  const auto arms = motion::part_channels(motion::humanoid_34(), "arms");
  auto chosen = midi_population();
  const auto clips = choice_clips(song, Rhythm{});
  const auto& generation = mutate_worth_looking(chosen.population, 0, 0.8, arms, clips, kPaper);
  dance::Choreographer choreographer(motion::humanoid_34());
  const auto parent =
      choreographer.perform(generation.dancers[0].genome, song, Rhythm{}, kPaper, 30);
  std::vector<bool> is_arm(parent.channels, false);
  for (const std::size_t c : arms) is_arm[c] = true;
  for (std::size_t slot = 1; slot < neat::kPopulationSize; ++slot) {
    const auto variant =
        choreographer.perform(generation.dancers[slot].genome, song, Rhythm{}, kPaper, 30);
    bool arms_moved = false;
    for (std::size_t f = 0; f < parent.frames; ++f)
      for (std::size_t c = 0; c < parent.channels; ++c) {
        const double p = parent.degrees[f * parent.channels + c];
        const double v = variant.degrees[f * parent.channels + c];
        if (is_arm[c])
          arms_moved = arms_moved || p != v;
        else
          ASSERT_EQ(p, v) << "slot " << slot << ", frame " << f << ", channel " << c;
      }
    EXPECT_TRUE(arms_moved) << "slot " << slot;
  }
}

TEST(MutateWorthLooking, ShowsVariantsMoreUnlikeEachOtherThanPlainMutants) {
  const InputMatrix song = made_up_song();
  const auto clips = choice_clips(song, Rhythm{});
  const auto population = midi_population(5).population;
  measure::MutationMeasureOptions options;
  options.rounds = 1;
  const auto plain = measure::measure_mutation(population, clips, kPaper, 0.5, options);
  // reach: every candidate may be shown, or (paper's default) the nearest 70%.
  const auto shown_with = [&](std::optional<double> reach) {
    options.breed = [&clips, reach](neat::Population& p, std::size_t pick,
                                    double power) -> const neat::Generation& {
      return mutate_worth_looking(p, pick, power, {}, clips, kPaper, {.reach_quantile = reach});
    };
    return measure::measure_mutation(population, clips, kPaper, 0.5, options);
  };
  const auto every = shown_with(1.0), nearer = shown_with(std::nullopt);
  EXPECT_GT(every.sibling_difference, 1.1 * plain.sibling_difference);
  EXPECT_GT(every.variant_difference, plain.variant_difference);
  EXPECT_GT(nearer.sibling_difference, plain.sibling_difference);
  EXPECT_LT(nearer.variant_difference, every.variant_difference);  // the farthest left out
}

TEST(MutateRequest, PlainWithoutASongAndRefusesASongOfTheOtherKind) {
  auto file = midi_population(), direct = midi_population();
  mutate(file, {.pick = 3, .power = 0.4, .parts = std::nullopt, .song = nullptr});
  direct.population.mutate(3, 0.4);
  EXPECT_EQ(file.population.state(), direct.population.state());

  song::Heard audio;
  audio.inputs.kind = InputKind::audio;
  audio.inputs.names.assign(16, "band");
  audio.inputs.values.assign(16 * 400, 0.5f);
  EXPECT_THROW(
      mutate(file, {.pick = 0, .power = std::nullopt, .parts = std::nullopt, .song = &audio}),
      std::invalid_argument);
  EXPECT_THROW(mutate(file, {.pick = 0, .power = 0.5, .parts = "wings", .song = nullptr}),
               std::invalid_argument);
}

TEST(ChoiceClips, AShortSongIsOneClip) {
  const auto clips = choice_clips(made_up_song(40), Rhythm{});
  ASSERT_EQ(clips.size(), 1u);
  EXPECT_EQ(clips[0].inputs.steps(), 40u);
  EXPECT_EQ(choice_clips(made_up_song(), Rhythm{}).size(), measure::kClipCount);
}

}  // namespace
}  // namespace dancevo::breeding
