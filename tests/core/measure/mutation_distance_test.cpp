// The clip measure of measure/mutation_distance.hpp on a made-up song: what
// it must be whatever the calibration (mutation_calibration_test.cpp has the
// bands on real songs).
#include <gtest/gtest.h>

#include <stdexcept>

#include "formats/input_kinds.hpp"
#include "measure/mutation_distance.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "neat/random.hpp"

namespace dancevo::measure {
namespace {

// 20 s of MIDI-shaped inputs that change every step.
InputMatrix made_up_song() {
  InputMatrix song;
  song.kind = InputKind::midi;
  song.names = {"beat", "measure", "position", "drums"};
  neat::Random random(5);
  for (std::size_t s = 0; s < 860; ++s)
    for (int c = 0; c < 4; ++c) song.values.push_back(static_cast<float>(random.uniform()));
  return song;
}

neat::Population population(const neat::NeatParameters& parameters = {}) {
  return neat::Population::random(InputKind::midi, formats::dancer_shape(InputKind::midi), 9,
                                  parameters);
}

MutationMeasureOptions options(std::size_t rounds, std::size_t unrelated_dancers) {
  MutationMeasureOptions o;
  o.rounds = rounds;
  o.unrelated_dancers = unrelated_dancers;
  return o;
}

const motion::Motion kPaper = motion::motion_with_defaults(motion::MotionModel::paper);

TEST(ClipDifference, IsZeroForTheSameDanceAndTheMeanAbsoluteDifferenceOtherwise) {
  const auto clips = cut_clips(made_up_song(), Rhythm{}, 2, 1.0);
  dance::Choreographer choreographer(motion::humanoid_34());
  const auto pop = population();
  const auto a = dance_clips(choreographer, pop.dancer(0).genome, clips, kPaper, 30.0);
  const auto b = dance_clips(choreographer, pop.dancer(1).genome, clips, kPaper, 30.0);
  EXPECT_EQ(clip_difference(a, a), 0.0);
  double sum = 0.0, count = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c)
    for (std::size_t k = 0; k < a[c].degrees.size(); ++k, count += 1.0)
      sum += std::abs(a[c].degrees[k] - b[c].degrees[k]);
  EXPECT_DOUBLE_EQ(clip_difference(a, b), sum / count);
  EXPECT_GT(clip_difference(a, b), 1.0);
  const std::vector<std::size_t> first{0};
  double first_sum = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c)
    for (std::size_t f = 0; f < a[c].frames; ++f)
      first_sum += std::abs(a[c].degrees[f * a[c].channels] - b[c].degrees[f * b[c].channels]);
  EXPECT_DOUBLE_EQ(clip_difference(a, b, first),
                   first_sum / static_cast<double>(a.size() * a[0].frames));
  const std::vector<std::size_t> outside{34};
  EXPECT_THROW(clip_difference(a, b, outside), std::invalid_argument);
  EXPECT_THROW(clip_difference(a, ClipDances(a.begin(), a.begin() + 1)), std::invalid_argument);
}

TEST(MeasureMutation, CopiesMeasureZero) {
  // Nothing can change: power 0 and no structural mutation.
  neat::NeatParameters still;
  still.mutation.add_node_probability = 0.0;
  still.mutation.add_connection_probability = 0.0;
  still.mutation.toggle_enable_probability = 0.0;
  const auto clips = cut_clips(made_up_song(), Rhythm{});
  const auto m = measure_mutation(population(still), clips, kPaper, 0.0, options(1, 12));
  EXPECT_EQ(m.variant_difference, 0.0);
  EXPECT_EQ(m.ratio, 0.0);
  EXPECT_EQ(m.variants, 20u);
  EXPECT_EQ(m.unrelated_pairs, 66u);
  EXPECT_GT(m.unrelated_difference, 1.0);
}

TEST(MeasureMutation, GrowsWithPowerAndLeavesThePopulationAlone) {
  const auto clips = cut_clips(made_up_song(), Rhythm{});
  const auto pop = population();
  const auto before = pop.state();
  const auto low = measure_mutation(pop, clips, kPaper, 0.1);
  const auto high = measure_mutation(pop, clips, kPaper, 1.0);
  EXPECT_EQ(pop.state(), before);
  EXPECT_EQ(low.unrelated_difference, high.unrelated_difference);  // the same baseline
  EXPECT_GT(low.ratio, 0.0);
  EXPECT_GT(high.ratio, 2.0 * low.ratio);
}

TEST(MeasureMutation, RefusesWrongArguments) {
  const auto clips = cut_clips(made_up_song(), Rhythm{});
  const auto pop = population();
  EXPECT_THROW(measure_mutation(pop, clips, kPaper, 1.5), std::invalid_argument);
  EXPECT_THROW(measure_mutation(pop, clips, kPaper, 0.5, options(0, 12)), std::invalid_argument);
  EXPECT_THROW(measure_mutation(pop, clips, kPaper, 0.5, options(4, 1)), std::invalid_argument);
  EXPECT_THROW(measure_mutation(pop, {}, kPaper, 0.5), std::invalid_argument);
  InputMatrix audio_shaped = made_up_song();
  audio_shaped.names.push_back("extra");
  audio_shaped.values.resize(audio_shaped.values.size() / 4 * 5);
  EXPECT_THROW(measure_mutation(pop, cut_clips(audio_shaped, Rhythm{}), kPaper, 0.5),
               std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::measure
