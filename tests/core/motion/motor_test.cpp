// The motor model's two pieces: output -> phase rate, and the starting phase.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "motion/motor.hpp"

namespace dancevo::motion {
namespace {

Channel channel_with_limits(double min_degrees, double max_degrees) {
  Channel channel;
  channel.name = "test.pitch";
  channel.bone = "test";
  channel.min_degrees = min_degrees;
  channel.max_degrees = max_degrees;
  return channel;
}

TEST(MotionMotor, OutputMapsLinearlyOntoPlusMinusPointTwo) {
  EXPECT_EQ(phase_rate(1.0f), 0.2);
  EXPECT_EQ(phase_rate(0.0f), -0.2);
  EXPECT_EQ(phase_rate(0.5f), 0.0);
  EXPECT_EQ(phase_rate(0.75f), 0.1);
  EXPECT_EQ(phase_rate(0.25f), -0.1);
  static_assert(phase_rate(1.0f) == kMaxPhaseRate);
}

TEST(MotionMotor, StartsAtRestWhenRestIsWithinTheLimits) {
  EXPECT_EQ(initial_phase(channel_with_limits(-20, 20)), 0.0);
  EXPECT_DOUBLE_EQ(initial_phase(channel_with_limits(-15, 35)), std::asin(-0.4));
  EXPECT_DOUBLE_EQ(initial_phase(channel_with_limits(0, 140)), -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(initial_phase(channel_with_limits(-40, 0)), std::numbers::pi / 2);
  for (const auto& channel : {channel_with_limits(-15, 35), channel_with_limits(-45, 150),
                              channel_with_limits(0, 110), channel_with_limits(-40, 20)}) {
    EXPECT_NEAR(angle_at_phase(channel, initial_phase(channel)), 0.0, 1e-12) << channel.min_degrees;
  }
}

TEST(MotionMotor, StartsAtTheNearestLimitWhenRestIsOutside) {
  const Channel above = channel_with_limits(10, 50);
  EXPECT_DOUBLE_EQ(initial_phase(above), -std::numbers::pi / 2);
  EXPECT_NEAR(angle_at_phase(above, initial_phase(above)), 10.0, 1e-12);
  const Channel below = channel_with_limits(-50, -10);
  EXPECT_DOUBLE_EQ(initial_phase(below), std::numbers::pi / 2);
  EXPECT_NEAR(angle_at_phase(below, initial_phase(below)), -10.0, 1e-12);
}

TEST(MotionMotor, AngleFollowsTheSineBetweenTheLimits) {
  const Channel channel = channel_with_limits(-15, 35);  // middle 10, half range 25
  EXPECT_DOUBLE_EQ(angle_at_phase(channel, std::numbers::pi / 2), 35.0);
  EXPECT_DOUBLE_EQ(angle_at_phase(channel, -std::numbers::pi / 2), -15.0);
  EXPECT_DOUBLE_EQ(angle_at_phase(channel, std::numbers::pi / 6), 10.0 + 12.5);
  EXPECT_DOUBLE_EQ(angle_at_phase(channel, 0.0), 10.0);
}

}  // namespace
}  // namespace dancevo::motion
