// The figures that judge a dance, on performances made by hand.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "measure/dance_figures.hpp"

namespace dancevo::measure {
namespace {

constexpr double kFps = 30.0;

// One channel whose angle moves by `speed(t) / fps` each frame.
template <class Speed>
motion::Performance moving(double seconds, Speed speed) {
  motion::Performance p;
  p.fps = kFps;
  p.channels = 1;
  p.frames = static_cast<std::size_t>(seconds * kFps);
  double angle = 0.0;
  for (std::size_t f = 0; f < p.frames; ++f) {
    if (f > 0) angle += speed(static_cast<double>(f) / kFps) / kFps;
    p.degrees.push_back(angle);
  }
  return p;
}

Rhythm levels(double seconds, float db) {
  Rhythm r;
  r.level_db.assign(static_cast<std::size_t>(seconds / r.step_seconds), db);
  return r;
}

TEST(DanceFigures, JointSpeedIsTheMeanAbsoluteChangePerSecond) {
  const auto p = moving(2.0, [](double) { return 90.0; });
  for (const double s : joint_speed(p)) EXPECT_NEAR(s, 90.0, 1e-9);
}

TEST(DanceFigures, SilentStretchesLastAtLeastTwoSeconds) {
  Rhythm r = levels(20.0, -20.0f);
  const auto step = [&](double t) { return static_cast<std::size_t>(t / r.step_seconds); };
  for (std::size_t k = step(5.0); k < step(8.0); ++k) r.level_db[k] = -70.0f;    // 3 s
  for (std::size_t k = step(12.0); k < step(13.0); ++k) r.level_db[k] = -90.0f;  // 1 s
  const auto silent = silent_stretches(r);
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_NEAR(silent[0].from, 5.0, 0.03);
  EXPECT_NEAR(silent[0].to, 8.0, 0.03);
}

TEST(DanceFigures, SilenceRatioCompareSpeedInAndOutOfSilence) {
  Rhythm r = levels(20.0, -20.0f);
  for (std::size_t k = 0; k < r.steps(); ++k)
    if ((static_cast<double>(k) + 0.5) * r.step_seconds >= 10.0) r.level_db[k] = kSilentLevelDb;
  const auto p = moving(20.0, [](double t) { return t < 10.0 ? 100.0 : 10.0; });
  const auto f = dance_figures(p, r, {});
  EXPECT_NEAR(f.silence_ratio, 0.1, 0.01);
  EXPECT_NEAR(f.mean_speed, 100.0, 1.0);
  EXPECT_TRUE(std::isnan(f.beat.modulation));  // no beats to fold over
  EXPECT_TRUE(std::isnan(dance_figures(p, levels(20.0, -20.0f), {}).silence_ratio));
}

TEST(DanceFigures, LoudnessRFollowsSpeedAgainstDecibels) {
  Rhythm r = levels(40.0, 0.0f);
  for (std::size_t k = 0; k < r.steps(); ++k) {
    const double t = (static_cast<double>(k) + 0.5) * r.step_seconds;
    r.level_db[k] = static_cast<float>(-30.0 + 10.0 * std::sin(t / 3.0));
  }
  const auto along = moving(40.0, [](double t) { return 100.0 + 40.0 * std::sin(t / 3.0); });
  const auto against = moving(40.0, [](double t) { return 100.0 - 40.0 * std::sin(t / 3.0); });
  EXPECT_GT(dance_figures(along, r, {}).loudness_r, 0.99);
  EXPECT_LT(dance_figures(against, r, {}).loudness_r, -0.99);
}

TEST(DanceFigures, BeatFoldPeaksWhereTheSpeedDoesAndItsControlIsFlat) {
  const double beat = 0.5;
  std::vector<double> beats;
  for (double t = 0.0; t < 60.0; t += beat) beats.push_back(t);
  // Fast for the first tenth of each beat, slow after.
  const auto p = moving(60.0, [&](double t) { return std::fmod(t, beat) < 0.05 ? 300.0 : 30.0; });
  const auto f = dance_figures(p, levels(60.0, -20.0f), beats);
  EXPECT_GT(f.beat.profile[0], 2.0);
  EXPECT_GT(f.beat.modulation, 2.0);
  EXPECT_LT(f.beat_control, 0.2 * f.beat.modulation);
}

TEST(DanceFigures, VarietyIsTheMedianPairwiseDifference) {
  std::vector<motion::Performance> five;
  for (int d = 0; d < 5; ++d) {
    auto p = moving(1.0, [](double) { return 0.0; });
    for (double& a : p.degrees) a = 10.0 * d;
    five.push_back(p);
  }
  // Pair differences 10 (4 pairs), 20 (3), 30 (2), 40 (1): the median of ten is 20.
  EXPECT_NEAR(variety(five), 20.0, 1e-12);
  five[1].degrees.pop_back();
  EXPECT_THROW(variety(five), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::measure
