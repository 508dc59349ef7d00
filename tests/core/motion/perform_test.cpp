// perform(): network outputs over a song -> joint angles at any frame rate.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "common/input_matrix.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/perform.hpp"

namespace dancevo::motion {
namespace {

constexpr std::size_t kChannels = 34;
// Angles are compared to independently computed ones within this many degrees.
// The only differences are rounding in the phase sum and in the sine.
constexpr double kDegreesTolerance = 1e-9;

std::vector<float> constant_outputs(std::size_t steps, float value) {
  return std::vector<float>(steps * kChannels, value);
}

std::vector<float> random_outputs(std::size_t steps, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> outputs(steps * kChannels);
  for (float& output : outputs) output = uniform(generator);
  return outputs;
}

std::size_t index_of(const char* name) {
  const auto index = humanoid_34().channel_index(name);
  EXPECT_TRUE(index.has_value()) << name;
  return index.value_or(0);
}

// The model written out the slow, obvious way, in long double: the phase at
// time t is the starting phase, plus every whole step's increment before t, plus
// the part of the current step's increment up to t.
double reference_angle(const Channel& channel, const std::vector<float>& outputs, std::size_t steps,
                       double step_seconds, std::size_t column, double t) {
  const long double mid = (channel.min_degrees + channel.max_degrees) / 2.0L;
  const long double half = (channel.max_degrees - channel.min_degrees) / 2.0L;
  long double phase = std::asin(std::clamp(-mid / half, -1.0L, 1.0L));
  const long double position = t / static_cast<long double>(step_seconds);
  const long double scale = step_seconds / static_cast<long double>(kStepSeconds);
  for (std::size_t k = 0; k < steps && k < position; ++k) {
    const long double rate = (2.0L * outputs[k * kChannels + column] - 1.0L) * 0.2L;
    const long double covered = std::min(1.0L, position - k);
    phase += rate * scale * covered;
  }
  return static_cast<double>(mid + half * std::sin(phase));
}

void expect_rejected(const std::function<void()>& call, const std::string& expected_problem) {
  try {
    call();
    FAIL() << "accepted input that should give: " << expected_problem;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "<memory>");
    EXPECT_NE(error.problem().find(expected_problem), std::string::npos) << error.problem();
  }
}

TEST(MotionPerform, FullActivationTurnsThePhaseByPointTwoPerReferenceStep) {
  const std::size_t steps = 100;  // 2.32 s
  const auto outputs = constant_outputs(steps, 1.0f);
  const Performance dance = perform(outputs, steps, kStepSeconds, 30.0, humanoid_34());

  // Known answers, computed by hand (Python): at t = 1 s the phase has grown by
  // 0.2 * 44100 / 1024 = 8.61328125 rad.
  const std::size_t hips_heading = index_of("hips.heading");  // [-20, 20], starts at phase 0
  const std::size_t spine_pitch = index_of("spine.pitch");    // [-15, 35], starts at asin(-0.4)
  EXPECT_NEAR(dance.frame(30)[hips_heading], 14.506366849231968, kDegreesTolerance);
  EXPECT_NEAR(dance.frame(30)[spine_pitch], 33.50326716290127, kDegreesTolerance);
  EXPECT_NEAR(dance.frame(1)[hips_heading], 5.663622211862261, kDegreesTolerance);

  // Every channel and frame against mid + half * sin(phase0 + 0.2 * t / kStepSeconds).
  const ChannelMap& map = humanoid_34();
  for (std::size_t f = 0; f < dance.frames; ++f) {
    const double t = std::min(dance.time(f), steps * kStepSeconds);
    for (std::size_t c = 0; c < kChannels; ++c) {
      const Channel& channel = map.channels[c];
      const double mid = (channel.min_degrees + channel.max_degrees) / 2;
      const double half = (channel.max_degrees - channel.min_degrees) / 2;
      const double expected =
          mid + half * std::sin(std::asin(-mid / half) + 0.2 * t / kStepSeconds);
      ASSERT_NEAR(dance.frame(f)[c], expected, kDegreesTolerance) << channel.name << " frame " << f;
    }
  }
}

TEST(MotionPerform, FullActivationAtStepTimesIsTheHandComputedSine) {
  // One frame per step: frame k is at the start of step k, after k whole steps.
  const std::size_t steps = 50;
  const auto outputs = constant_outputs(steps, 1.0f);
  const double fps = 44100.0 / 1024.0;
  const Performance dance = perform(outputs, steps, kStepSeconds, fps, humanoid_34());
  ASSERT_EQ(dance.frames, steps + 1);
  const std::size_t c = index_of("head.heading");  // [-55, 55]
  for (std::size_t k = 0; k <= steps; ++k) {
    EXPECT_NEAR(dance.frame(k)[c], 55.0 * std::sin(0.2 * static_cast<double>(k)), kDegreesTolerance)
        << "step " << k;
  }
}

TEST(MotionPerform, HalfActivationHoldsEveryJointStillAtRest) {
  const std::size_t steps = 200;
  const auto outputs = constant_outputs(steps, 0.5f);
  const Performance dance = perform(outputs, steps, kStepSeconds, 30.0, humanoid_34());
  for (std::size_t f = 0; f < dance.frames; ++f) {
    for (std::size_t c = 0; c < kChannels; ++c) {
      ASSERT_EQ(dance.frame(f)[c], dance.frame(0)[c]) << "frame " << f << " channel " << c;
      ASSERT_NEAR(dance.frame(f)[c], 0.0, 1e-12) << "channel " << c;
    }
  }
}

TEST(MotionPerform, ZeroActivationMovesBackward) {
  const std::size_t steps = 100;
  const auto outputs = constant_outputs(steps, 0.0f);
  const Performance dance = perform(outputs, steps, kStepSeconds, 30.0, humanoid_34());
  const std::size_t c = index_of("hips.heading");  // [-20, 20]
  EXPECT_LT(dance.frame(1)[c], 0.0);
  EXPECT_NEAR(dance.frame(30)[c], -14.506366849231968, kDegreesTolerance);
  for (std::size_t f = 0; f < dance.frames; ++f) {
    EXPECT_NEAR(dance.frame(f)[c], 20.0 * std::sin(-0.2 * dance.time(f) / kStepSeconds),
                kDegreesTolerance);
  }
}

TEST(MotionPerform, ASignChangeOfTheRateReversesTheMotion) {
  // Full speed forward for n steps, then full speed back for n steps: the motion
  // retraces itself, so the frame j after the turn equals the frame j before it,
  // and the dancer ends where it began.
  const std::size_t n = 86;
  std::vector<float> outputs = constant_outputs(2 * n, 1.0f);
  std::fill(outputs.begin() + n * kChannels, outputs.end(), 0.0f);
  const double fps = 44100.0 / 1024.0;  // a frame at every step boundary
  const Performance dance = perform(outputs, 2 * n, kStepSeconds, fps, humanoid_34());
  ASSERT_EQ(dance.frames, 2 * n + 1);
  for (std::size_t c = 0; c < kChannels; ++c) {
    for (std::size_t j = 0; j <= n; ++j) {
      ASSERT_NEAR(dance.frame(n + j)[c], dance.frame(n - j)[c], kDegreesTolerance)
          << "channel " << c << " j " << j;
    }
    EXPECT_NEAR(dance.frame(2 * n)[c], 0.0, kDegreesTolerance);
  }
  // And it did move in between.
  EXPECT_GT(std::abs(dance.frame(n / 2)[index_of("hips.heading")]), 1.0);
}

TEST(MotionPerform, SameMotionAt24And30And60FpsAtSharedTimes) {
  // 24, 30 and 60 fps share a frame every 1/6 s: frames 4j, 5j and 10j.
  const std::size_t steps = 2000;  // 46 s
  const auto outputs = random_outputs(steps, 7);
  const Performance at24 = perform(outputs, steps, kStepSeconds, 24.0, humanoid_34());
  const Performance at30 = perform(outputs, steps, kStepSeconds, 30.0, humanoid_34());
  const Performance at60 = perform(outputs, steps, kStepSeconds, 60.0, humanoid_34());
  std::size_t shared = 0;
  for (std::size_t j = 0; 10 * j < at60.frames; ++j) {
    ASSERT_LT(4 * j, at24.frames);
    ASSERT_LT(5 * j, at30.frames);
    for (std::size_t c = 0; c < kChannels; ++c) {
      ASSERT_NEAR(at24.frame(4 * j)[c], at60.frame(10 * j)[c], kDegreesTolerance);
      ASSERT_NEAR(at30.frame(5 * j)[c], at60.frame(10 * j)[c], kDegreesTolerance);
    }
    ++shared;
  }
  EXPECT_EQ(shared, 279u);  // floor(2000 * 1024 / 44100 * 6) + 1
}

TEST(MotionPerform, MatchesTheModelWrittenOutSlowly) {
  const std::size_t steps = 300;
  const auto outputs = random_outputs(steps, 11);
  for (const double fps : {24.0, 29.97, 60.0, 100.0}) {
    const Performance dance = perform(outputs, steps, kStepSeconds, fps, humanoid_34());
    for (std::size_t f = 0; f < dance.frames; ++f) {
      for (std::size_t c = 0; c < kChannels; ++c) {
        const double expected = reference_angle(humanoid_34().channels[c], outputs, steps,
                                                kStepSeconds, c, dance.time(f));
        ASSERT_NEAR(dance.frame(f)[c], expected, kDegreesTolerance)
            << "fps " << fps << " frame " << f << " channel " << c;
      }
    }
  }
}

TEST(MotionPerform, SpeedDependsOnTimeNotOnTheStepLength) {
  // The same activation cut into steps of a different length moves the same.
  const double seconds = 3.0;
  const std::size_t reference_steps = static_cast<std::size_t>(seconds / kStepSeconds);
  const std::size_t short_steps = static_cast<std::size_t>(seconds / 0.005);
  const auto at_reference = perform(constant_outputs(reference_steps, 0.9f), reference_steps,
                                    kStepSeconds, 30.0, humanoid_34());
  const auto at_short =
      perform(constant_outputs(short_steps, 0.9f), short_steps, 0.005, 30.0, humanoid_34());
  for (std::size_t f = 0; f < std::min(at_reference.frames, at_short.frames); ++f) {
    for (std::size_t c = 0; c < kChannels; ++c) {
      ASSERT_NEAR(at_reference.frame(f)[c], at_short.frame(f)[c], kDegreesTolerance);
    }
  }
}

TEST(MotionPerform, AnglesNeverLeaveTheLimits) {
  // Random outputs with many saturated ones, so every joint reaches its ends.
  const std::size_t steps = 5000;
  auto outputs = random_outputs(steps, 3);
  for (std::size_t i = 0; i < outputs.size(); i += 3) outputs[i] = (i % 2 == 0) ? 1.0f : 0.0f;
  const Performance dance = perform(outputs, steps, kStepSeconds, 60.0, humanoid_34());
  const ChannelMap& map = humanoid_34();
  std::vector<double> lowest(kChannels, 1e9), highest(kChannels, -1e9);
  for (std::size_t f = 0; f < dance.frames; ++f) {
    for (std::size_t c = 0; c < kChannels; ++c) {
      const double angle = dance.frame(f)[c];
      ASSERT_GE(angle, map.channels[c].min_degrees) << map.channels[c].name;
      ASSERT_LE(angle, map.channels[c].max_degrees) << map.channels[c].name;
      lowest[c] = std::min(lowest[c], angle);
      highest[c] = std::max(highest[c], angle);
    }
  }
  // Constant full speed sweeps the whole range: the limits are reached, not just respected.
  const Performance sweep =
      perform(constant_outputs(200, 1.0f), 200, kStepSeconds, 60.0, humanoid_34());
  for (std::size_t c = 0; c < kChannels; ++c) {
    double low = 1e9, high = -1e9;
    for (std::size_t f = 0; f < sweep.frames; ++f) {
      low = std::min(low, sweep.frame(f)[c]);
      high = std::max(high, sweep.frame(f)[c]);
    }
    EXPECT_NEAR(low, map.channels[c].min_degrees, 0.05 * map.channels[c].half_range_degrees());
    EXPECT_NEAR(high, map.channels[c].max_degrees, 0.05 * map.channels[c].half_range_degrees());
  }
}

TEST(MotionPerform, TheFirstFrameIsTheRestPose) {
  const std::size_t steps = 100;
  const Performance dance =
      perform(random_outputs(steps, 5), steps, kStepSeconds, 30.0, humanoid_34());
  for (std::size_t c = 0; c < kChannels; ++c) EXPECT_NEAR(dance.frame(0)[c], 0.0, 1e-12) << c;
}

TEST(MotionPerform, AJointWhoseLimitsExcludeRestStartsAtTheNearestLimit) {
  ChannelMap map = humanoid_34();
  map.channels[0].min_degrees = 10.0;
  map.channels[0].max_degrees = 50.0;
  map.channels[1].min_degrees = -50.0;
  map.channels[1].max_degrees = -10.0;
  const Performance dance = perform(random_outputs(10, 1), 10, kStepSeconds, 30.0, map);
  EXPECT_NEAR(dance.frame(0)[0], 10.0, 1e-12);
  EXPECT_NEAR(dance.frame(0)[1], -10.0, 1e-12);
}

TEST(MotionPerform, FrameCountCoversTheSongIncludingItsEnd) {
  EXPECT_EQ(frame_count(10, 0.1, 30.0), 31u);  // exactly 1 s: frames 0 .. 30
  EXPECT_EQ(frame_count(3, 0.3, 30.0), 28u);   // 0.9 s, although 3 * 0.3 * 30 < 27 in doubles
  EXPECT_EQ(frame_count(0, kStepSeconds, 30.0), 1u);
  EXPECT_EQ(frame_count(43, kStepSeconds, 30.0), 30u);  // 0.9985 s
  // A 4-minute song: ceil(240 / kStepSeconds) steps.
  EXPECT_EQ(frame_count(10336, kStepSeconds, 30.0), 7201u);  // 240.0036 s
  for (const double fps : {24.0, 25.0, 30.0, 60.0}) {
    const std::size_t steps = 1234;
    const std::size_t frames = frame_count(steps, kStepSeconds, fps);
    const double duration = steps * kStepSeconds;
    EXPECT_LE((frames - 1) / fps, duration + 1e-9);
    EXPECT_GT(frames / fps, duration);
  }
}

TEST(MotionPerform, AFrameAfterTheLastStepHoldsTheFinalPose) {
  // 3 steps of 0.3 s at 30 fps: frame 27 is at 0.9 s, the end of the song.
  const auto outputs = random_outputs(3, 9);
  const Performance dance = perform(outputs, 3, 0.3, 30.0, humanoid_34());
  ASSERT_EQ(dance.frames, 28u);
  for (std::size_t c = 0; c < kChannels; ++c) {
    EXPECT_NEAR(dance.frame(27)[c],
                reference_angle(humanoid_34().channels[c], outputs, 3, 0.3, c, 0.9),
                kDegreesTolerance);
  }
}

TEST(MotionPerform, DescribesItsFrames) {
  const Performance dance =
      perform(constant_outputs(100, 0.7f), 100, kStepSeconds, 25.0, humanoid_34());
  EXPECT_EQ(dance.frames, frame_count(100, kStepSeconds, 25.0));
  EXPECT_EQ(dance.channels, kChannels);
  EXPECT_EQ(dance.fps, 25.0);
  EXPECT_EQ(dance.degrees.size(), dance.frames * kChannels);
  EXPECT_EQ(dance.time(50), 2.0);
  EXPECT_EQ(dance.frame(3).data(), dance.degrees.data() + 3 * kChannels);
}

TEST(MotionPerform, BatchAndIntoGiveWhatPerformGives) {
  const std::size_t steps = 400;
  std::vector<std::vector<float>> dancers = {random_outputs(steps, 1), random_outputs(steps, 2),
                                             constant_outputs(steps, 0.25f)};
  const std::vector<std::span<const float>> views(dancers.begin(), dancers.end());
  const auto batch = perform_all(views, steps, kStepSeconds, 30.0, humanoid_34());
  ASSERT_EQ(batch.size(), 3u);
  for (std::size_t d = 0; d < dancers.size(); ++d) {
    const Performance one = perform(dancers[d], steps, kStepSeconds, 30.0, humanoid_34());
    EXPECT_EQ(batch[d].degrees, one.degrees);
    std::vector<double> into(one.degrees.size(), -1.0);
    perform_into(dancers[d], steps, kStepSeconds, 30.0, humanoid_34(), into);
    EXPECT_EQ(into, one.degrees);
  }
  const std::size_t per_dancer = batch[0].degrees.size();
  std::vector<double> block(3 * per_dancer, -1.0);
  perform_all_into(views, steps, kStepSeconds, 30.0, humanoid_34(), block);
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_TRUE(std::equal(batch[d].degrees.begin(), batch[d].degrees.end(),
                           block.begin() + static_cast<std::ptrdiff_t>(d * per_dancer)));
  }
  EXPECT_TRUE(perform_all({}, steps, kStepSeconds, 30.0, humanoid_34()).empty());
}

TEST(MotionPerform, BatchRejectsABadDancerByItsIndex) {
  const std::size_t steps = 20;
  std::vector<std::vector<float>> dancers = {random_outputs(steps, 1), random_outputs(steps, 2)};
  dancers[1][7] = -0.25f;
  const std::vector<std::span<const float>> views(dancers.begin(), dancers.end());
  expect_rejected([&] { perform_all(views, steps, kStepSeconds, 30.0, humanoid_34()); },
                  "dancer 1: network output at step 0, channel chest.roll is -0.25");
  std::vector<double> block(10);
  dancers[1][7] = 0.25f;
  expect_rejected([&] { perform_all_into(views, steps, kStepSeconds, 30.0, humanoid_34(), block); },
                  "the angle buffer holds 10 values, expected 2 dancers x 14 frames x 34 channels");
}

TEST(MotionPerform, RejectsBadInput) {
  const ChannelMap& map = humanoid_34();
  auto outputs = constant_outputs(10, 0.5f);
  expect_rejected([&] { perform(outputs, 11, kStepSeconds, 30.0, map); },
                  "got 340 network outputs, expected 11 steps x 34 channels");
  expect_rejected([&] { perform(std::span(outputs).first(339), 10, kStepSeconds, 30.0, map); },
                  "got 339 network outputs");
  expect_rejected([&] { perform(outputs, 10, kStepSeconds, 0.0, map); },
                  "fps must be a positive number");
  expect_rejected([&] { perform(outputs, 10, kStepSeconds, NAN, map); },
                  "fps must be a positive number");
  expect_rejected([&] { perform(outputs, 10, -1.0, 30.0, map); },
                  "step_seconds must be a positive number");
  expect_rejected([&] { perform(outputs, 10, kStepSeconds, 1e12, map); },
                  "more than a billion frames");
  outputs[5 * kChannels + 2] = 1.5f;
  expect_rejected([&] { perform(outputs, 10, kStepSeconds, 30.0, map); },
                  "network output at step 5, channel hips.roll is 1.5, outside [0, 1]");
  outputs[5 * kChannels + 2] = NAN;
  expect_rejected([&] { perform(outputs, 10, kStepSeconds, 30.0, map); },
                  "channel hips.roll is nan");
  outputs[5 * kChannels + 2] = 0.5f;
  std::vector<double> too_small(10);
  expect_rejected([&] { perform_into(outputs, 10, kStepSeconds, 30.0, map, too_small); },
                  "the angle buffer holds 10 values, expected 7 frames x 34 channels");
}

}  // namespace
}  // namespace dancevo::motion
