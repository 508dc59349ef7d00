// The order the leg solve tries the thigh's twists in (twist_search.hpp), on
// made-up limits, excesses and misses: the nearest twist within the limits,
// either way; where none is, the clamped leg nearest its target, the least
// excess first and kept when near enough.
#include "grounding/twist_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace dancevo::grounding::twist_search {
namespace {

constexpr double kDegrees = leg_geometry::kDegrees;

HalfTurn twist_of(double degrees) {
  return {std::cos(0.5 * degrees / kDegrees), std::sin(0.5 * degrees / kDegrees)};
}
// The twist in degrees, in (-180, 180].
double degrees_of(const HalfTurn& h) {
  double t = 2.0 * std::atan2(h.s, h.c) * kDegrees;
  while (t > 180.0) t -= 360.0;
  while (t <= -180.0) t += 360.0;
  return t;
}
// How far apart two twists are round the circle, in degrees.
double apart(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

TEST(TwistSearch, TheNearestTwistWithinTheLimitsIsTheirNearerEdge) {
  // Within 40 to 70 degrees: from 20, the edge at 40; from 100, the one at 70.
  const auto within = [](const HalfTurn& h) {
    const double t = degrees_of(h);
    return t >= 40.0 && t <= 70.0;
  };
  const auto from_below = nearest_within(twist_of(20.0), within);
  ASSERT_TRUE(from_below);
  EXPECT_NEAR(degrees_of(*from_below), 40.0, 0.04);
  EXPECT_TRUE(within(*from_below));
  const auto from_above = nearest_within(twist_of(100.0), within);
  ASSERT_TRUE(from_above);
  EXPECT_NEAR(degrees_of(*from_above), 70.0, 0.04);
}

TEST(TwistSearch, ATieBetweenTheTwoWaysGoesUpward) {
  // Within 30 to 40 degrees or -40 to -30: from 0 both are 30 away.
  const auto within = [](const HalfTurn& h) {
    const double t = std::abs(degrees_of(h));
    return t >= 30.0 && t <= 40.0;
  };
  const auto found = nearest_within(twist_of(0.0), within);
  ASSERT_TRUE(found);
  EXPECT_NEAR(degrees_of(*found), 30.0, 0.04);
}

TEST(TwistSearch, NoTwistWithinTheLimitsIsNone) {
  EXPECT_FALSE(nearest_within(twist_of(10.0), [](const HalfTurn&) { return false; }));
}

// Two dips of the excess round the turn: the deeper at 100 degrees, a
// shallower one at -100.
double two_dips(const HalfTurn& h) {
  const double t = degrees_of(h);
  return std::min(0.1 + apart(t, 100.0) / 100.0, 0.3 + apart(t, -100.0) / 100.0);
}

TEST(TwistSearch, WhereNoneIsWithinTheClampedLegNearestItsTargetIsKept) {
  // The least excess (at 100) clamps the leg half a metre off its target;
  // the other dip's leg comes within 2 mm: it is kept, and it was the last
  // leg kept.
  std::vector<double> tried;
  double last_kept = 0.0;
  const auto miss = [](double t) { return apart(t, -100.0) < 10.0 ? 0.002 : 0.5; };
  const HalfTurn chosen = nearest_ankle(
      twist_of(0.0), two_dips,
      [&](const HalfTurn& h) {
        tried.push_back(degrees_of(h));
        return miss(tried.back());
      },
      [&] { last_kept = tried.back(); });
  EXPECT_NEAR(degrees_of(chosen), -100.0, 3.0);
  EXPECT_EQ(last_kept, degrees_of(chosen));
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_NEAR(tried[0], 100.0, 3.0);  // the least excess first
}

TEST(TwistSearch, TheLeastExcessIsKeptWhenItsLegIsNearEnough) {
  std::vector<double> tried;
  int kept = 0;
  const HalfTurn chosen = nearest_ankle(
      twist_of(0.0), two_dips,
      [&](const HalfTurn& h) {
        tried.push_back(degrees_of(h));
        return apart(tried.back(), 100.0) < 10.0 ? kNearEnough : 0.0;
      },
      [&] { ++kept; });
  // Within kNearEnough: the other dip, though its leg would reach, is not tried.
  EXPECT_NEAR(degrees_of(chosen), 100.0, 3.0);
  EXPECT_EQ(tried.size(), 1u);
  EXPECT_EQ(kept, 1);
}

TEST(TwistSearch, AMissTiedWithTheLeastExcessKeepsTheLeastExcess) {
  const HalfTurn chosen = nearest_ankle(
      twist_of(0.0), two_dips, [&](const HalfTurn&) { return 0.3; }, [] {});
  EXPECT_NEAR(degrees_of(chosen), 100.0, 3.0);
}

}  // namespace
}  // namespace dancevo::grounding::twist_search
