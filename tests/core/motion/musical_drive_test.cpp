// The `musical` model's timing (motion/musical_drive.hpp) and its rendering
// (motion/perform.hpp with a Motion), on rhythms made by hand.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/musical_drive.hpp"
#include "motion/perform.hpp"

namespace dancevo::motion {
namespace {

constexpr std::size_t kChannels = 34;

Rhythm steady(std::size_t steps, float level_db, double bpm) {
  Rhythm rhythm;
  rhythm.level_db.assign(steps, level_db);
  for (double t = 0.25; t < static_cast<double>(steps) * kStepSeconds; t += 60.0 / bpm)
    rhythm.beats.push_back(t);
  rhythm.beat_source = BeatSource::tracked;
  return rhythm;
}

TEST(MusicalDrive, StandsStillInSilenceAndMovesFullyAtASteadyLevel) {
  const MusicalParameters p;
  const auto silent = loudness_drive(std::vector<float>(500, kSilentLevelDb), kStepSeconds, p);
  EXPECT_TRUE(std::all_of(silent.begin(), silent.end(), [](double d) { return d == 0.0; }));
  // One level all song long: the quiet and loud levels meet, the range is the
  // minimum, and the song sits at its loud end.
  const auto constant = loudness_drive(std::vector<float>(500, -20.0f), kStepSeconds, p);
  for (const double d : constant) EXPECT_NEAR(d, 1.0, 1e-9);
}

TEST(MusicalDrive, RisesLinearlyInDecibelsFromTheQuietToTheLoudLevel) {
  MusicalParameters p;
  p.loudness_window = 0.0;  // one step: the levels as they are
  std::vector<float> levels(1000, -40.0f);
  std::fill(levels.begin() + 500, levels.end(), -20.0f);
  levels[250] = -30.0f;
  const auto drive = loudness_drive(levels, kStepSeconds, p);
  EXPECT_NEAR(drive[100], p.quiet_drive, 1e-9);
  EXPECT_NEAR(drive[900], 1.0, 1e-9);
  EXPECT_NEAR(drive[250], p.quiet_drive + 0.5 * (1.0 - p.quiet_drive), 1e-9);
}

TEST(MusicalDrive, AccentAveragesOneAndPeaksWhereItSays) {
  const MusicalParameters p;
  double sum = 0.0, best = 0.0, where = 0.0;
  constexpr int kPoints = 100000;
  for (int i = 0; i < kPoints; ++i) {
    const double x = (i + 0.5) / kPoints;
    const double g = accent(x, p);
    sum += g;
    if (g > best) best = g, where = x;
  }
  EXPECT_NEAR(sum / kPoints, 1.0, 1e-6);
  EXPECT_NEAR(where, p.accent_peak, 1e-4);
  EXPECT_GE(accent(0.99, p), p.accent_floor);
}

TEST(MusicalDrive, BeatClockRunsOnBeforeTheFirstAndAfterTheLastBeat) {
  const std::vector<double> beats{1.0, 1.5, 2.0, 2.6};
  const auto clock = beat_clock(beats, 200, 0.02);        // step centres at 0.01, 0.03, ...
  EXPECT_NEAR(clock.period[0], 0.5, 1e-12);               // before the first: its interval
  EXPECT_NEAR(clock.phase[0], (0.01 - 0.0) / 0.5, 1e-9);  // beats at 0, 0.5, 1.0 ...
  EXPECT_NEAR(clock.period[110], 0.6, 1e-12);             // 2.21 s: between 2.0 and 2.6
  EXPECT_NEAR(clock.phase[110], 0.21 / 0.6, 1e-9);
  EXPECT_NEAR(clock.period[190], 0.6, 1e-12);               // 3.81 s: after the last, on
  EXPECT_NEAR(clock.phase[190], (3.81 - 3.8) / 0.6, 1e-9);  // beats at 3.2, 3.8, ...
  const auto none = beat_clock({}, 100, 0.02);
  EXPECT_NEAR(none.period[60], 0.5, 1e-12);
  EXPECT_NEAR(none.phase[60], 0.21 / 0.5, 1e-9);
  for (const double x : clock.phase) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
}

TEST(MusicalDrive, AccentsHalvesOfSlowBeatsAndCapsTheSpeed) {
  const MusicalParameters p;
  // 60 bpm: beats of 1 s, longer than accent_longest: accents every half beat.
  const MusicalDrive slow = musical_drive(steady(600, -10.0f, 60.0), p);
  std::vector<double> rate_at_half(2, 0.0);
  for (std::size_t k = 0; k < slow.steps(); ++k) {
    const double t = (static_cast<double>(k) + 0.5) * kStepSeconds - 0.25;
    if (t < 1.0) continue;
    const double half = t - std::floor(t / 0.5) * 0.5;
    if (half < 0.05) rate_at_half[std::fmod(t, 1.0) < 0.5 ? 0 : 1] += slow.phase_rate[k];
  }
  EXPECT_NEAR(rate_at_half[0], rate_at_half[1], 0.2 * rate_at_half[0]);
  // 300 bpm counts as the shortest beat (0.3 s): pi / 0.3 at most, times the accent.
  const MusicalDrive fast = musical_drive(steady(600, -10.0f, 300.0), p);
  const double cap =
      p.phase_per_beat / p.shortest_beat * p.loudest_drive * accent(p.accent_peak, p);
  for (const double rate : fast.phase_rate) EXPECT_LE(rate, cap + 1e-9);
}

TEST(MusicalDrive, ReachGrowsWithLoudness) {
  const MusicalParameters p;
  Rhythm rhythm = steady(2000, -50.0f, 120.0);
  std::fill(rhythm.level_db.begin() + 1000, rhythm.level_db.end(), -10.0f);
  const MusicalDrive drive = musical_drive(rhythm, p);
  EXPECT_NEAR(drive.reach[300], p.quiet_reach + (p.loud_reach - p.quiet_reach) * p.quiet_drive,
              1e-9);
  EXPECT_NEAR(drive.reach[1700], p.loud_reach, 1e-9);
}

TEST(MusicalDrive, RefusesUnusableParametersNamingThem) {
  const auto problem = [](MusicalParameters p) { return find_musical_problem(p).value_or(""); };
  MusicalParameters p;
  EXPECT_EQ(problem(p), "");
  p.accent_floor = 1.5;
  EXPECT_EQ(problem(p), "accent_floor must be a number in [0, 1]");
  p = {};
  p.quiet_percentile = 99.0;
  EXPECT_EQ(problem(p), "quiet_percentile must be below loud_percentile");
  p = {};
  p.output_smoothing = std::nan("");
  EXPECT_NE(problem(p).find("output_smoothing"), std::string::npos);
  p = {};
  p.quiet_reach = 0.9, p.loud_reach = 0.5;
  EXPECT_EQ(problem(p), "quiet_reach must not exceed loud_reach");
  p = {};
  p.phase_per_beat = -1;
  EXPECT_THROW(musical_drive(steady(10, -10.0f, 120.0), p), std::invalid_argument);
}

std::vector<float> wobbling_outputs(std::size_t steps) {
  std::vector<float> outputs(steps * kChannels);
  for (std::size_t k = 0; k < steps; ++k)
    for (std::size_t c = 0; c < kChannels; ++c)
      outputs[k * kChannels + c] =
          static_cast<float>(0.5 + 0.45 * std::sin(0.05 * static_cast<double>(k) + 0.7 * c));
  return outputs;
}

TEST(MusicalMotion, StartsAtRestAndHoldsStillWhenTheDriveIsZero) {
  const std::size_t steps = 400;
  const auto outputs = wobbling_outputs(steps);
  Rhythm rhythm = steady(steps, kSilentLevelDb, 120.0);
  const Motion musical{MotionModel::musical, {}};
  const std::span<const float> one[] = {outputs};
  const auto still = perform_all(one, steps, kStepSeconds, 30.0, humanoid_34(), musical, rhythm);
  const auto& degrees = still[0].degrees;
  for (std::size_t i = 0; i < kChannels; ++i) ASSERT_NEAR(degrees[i], 0.0, 1e-9) << i;  // rest
  for (std::size_t i = kChannels; i < degrees.size(); ++i)
    ASSERT_EQ(degrees[i], degrees[i % kChannels]) << i;  // and not a hair of motion
  // With sound, it moves and stays within the limits.
  rhythm.level_db.assign(steps, -12.0f);
  const auto moving = perform_all(one, steps, kStepSeconds, 30.0, humanoid_34(), musical, rhythm);
  const auto& map = humanoid_34();
  double travel = 0.0;
  for (std::size_t f = 0; f < moving[0].frames; ++f)
    for (std::size_t c = 0; c < kChannels; ++c) {
      const double a = moving[0].degrees[f * kChannels + c];
      ASSERT_GE(a, map.channels[c].min_degrees);
      ASSERT_LE(a, map.channels[c].max_degrees);
      if (f > 0) travel += std::abs(a - moving[0].degrees[(f - 1) * kChannels + c]);
    }
  EXPECT_GT(travel, 1000.0);
}

TEST(MusicalMotion, SharedFramesOfDifferentRatesAreIdentical) {
  const std::size_t steps = 600;
  const auto outputs = wobbling_outputs(steps);
  const Rhythm rhythm = steady(steps, -12.0f, 128.0);
  const Motion musical{MotionModel::musical, {}};
  const std::span<const float> one[] = {outputs};
  const auto at24 = perform_all(one, steps, kStepSeconds, 24.0, humanoid_34(), musical, rhythm);
  const auto at60 = perform_all(one, steps, kStepSeconds, 60.0, humanoid_34(), musical, rhythm);
  for (std::size_t f = 0; f < at24[0].frames; f += 4)  // every 1/6 s
    for (std::size_t c = 0; c < kChannels; ++c)
      ASSERT_EQ(at24[0].degrees[f * kChannels + c], at60[0].degrees[(f / 4 * 10) * kChannels + c]);
}

TEST(MusicalMotion, PaperThroughTheModelApiIsThePaperModelExactly) {
  const std::size_t steps = 500;
  const auto outputs = wobbling_outputs(steps);
  const std::span<const float> one[] = {outputs};
  const auto old_api = perform_all(one, steps, kStepSeconds, 30.0, humanoid_34());
  const auto new_api = perform_all(one, steps, kStepSeconds, 30.0, humanoid_34(), Motion{},
                                   steady(3, -10.0f, 100.0));  // the rhythm is ignored
  EXPECT_EQ(old_api[0].degrees, new_api[0].degrees);
}

TEST(MusicalMotion, NeedsTheRhythmOfTheSameSong) {
  const std::size_t steps = 100;
  const auto outputs = wobbling_outputs(steps);
  const std::span<const float> one[] = {outputs};
  std::vector<double> degrees(frame_count(steps, kStepSeconds, 30.0) * kChannels);
  try {
    perform_all_into(one, steps, kStepSeconds, 30.0, humanoid_34(),
                     Motion{MotionModel::musical, {}, false}, steady(99, -10.0f, 120.0), degrees);
    FAIL() << "a rhythm of another length was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("rhythm has 99 steps"), std::string::npos) << error.problem();
  }
  MusicalParameters bad;
  bad.accent_peak = 0.0;
  EXPECT_THROW(
      perform_all_into(one, steps, kStepSeconds, 30.0, humanoid_34(),
                       Motion{MotionModel::musical, bad, false}, steady(steps, -10.0f, 120.0), degrees),
      InputError);
}

}  // namespace
}  // namespace dancevo::motion
