// The two smoothers of the root path: heights above a floor line with a bounded
// bend, and velocity changes bounded in length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "grounding/envelope.hpp"

namespace dancevo::grounding {
namespace {

// The most z bends down and up (its most negative second difference, negated,
// and its most positive).
Bend bends_of(const std::vector<double>& z) {
  Bend most;
  for (std::size_t f = 1; f + 1 < z.size(); ++f) {
    const double second = z[f - 1] + z[f + 1] - 2.0 * z[f];
    most.down = std::max(most.down, -second), most.up = std::max(most.up, second);
  }
  return most;
}

// The largest second difference either way.
double largest_bend(const std::vector<double>& z) {
  const Bend most = bends_of(z);
  return std::max(most.down, most.up);
}

Bend even(double a) { return {a, a}; }

TEST(GroundingEnvelope, StaysAboveAndBendsAtMostTheBound) {
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (const double a : {0.0005, 0.01, 0.2}) {
    std::vector<double> g(2000), z(2000);
    double walk = 0.0;
    for (double& value : g) value = walk += noise(random);
    bounded_bend_above(g, even(a), z);
    for (std::size_t f = 0; f < g.size(); ++f) EXPECT_GE(z[f], g[f]);
    EXPECT_LE(largest_bend(z), a * (1.0 + 1e-9) + 1e-12) << "a = " << a;
  }
}

TEST(GroundingEnvelope, AGentleCurveIsKeptExactly) {
  std::vector<double> g(500), z(500);
  for (std::size_t f = 0; f < g.size(); ++f) g[f] = 0.3 * std::sin(static_cast<double>(f) / 40.0);
  bounded_bend_above(g, even(0.001), z);  // the curve bends by at most 0.3 / 1600 < 0.001
  for (std::size_t f = 0; f < g.size(); ++f) EXPECT_DOUBLE_EQ(z[f], g[f]);
}

TEST(GroundingEnvelope, AKinkIsRoundedFromAboveOnlyAroundIt) {
  // A V (the root must stop going down and go up at once): z fills it with a
  // parabola of the largest bend allowed, and is g again away from it.
  std::vector<double> g(201), z(201);
  for (std::size_t f = 0; f < g.size(); ++f) g[f] = 0.01 * std::abs(static_cast<double>(f) - 100.0);
  const double a = 0.001;
  bounded_bend_above(g, even(a), z);
  EXPECT_GT(z[100], g[100] + 1e-3);
  EXPECT_DOUBLE_EQ(z[0], g[0]);
  EXPECT_DOUBLE_EQ(z[200], g[200]);
  EXPECT_LE(largest_bend(z), a * (1.0 + 1e-9));
  // A spike up (the body reaches down suddenly) is bridged from above too.
  std::vector<double> spike(101, 0.0), over(101);
  spike[50] = 0.05;
  bounded_bend_above(spike, even(a), over);
  EXPECT_GE(over[50], 0.05);
  EXPECT_GT(over[45], 0.0);
  EXPECT_LE(largest_bend(over), a * (1.0 + 1e-9));
}

TEST(GroundingEnvelope, FallsAndCatchesHaveTheirOwnBounds) {
  // A random walk bounded by a drop of 0.02 and a push of 0.005 per frame
  // squared, above and below: each bound holds on its own side, and each is
  // reached (so neither is the other's).
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> g(3000), above(3000), below(3000);
  double walk = 0.0;
  for (double& value : g) value = walk += noise(random);
  const Bend bend{0.02, 0.005};
  bounded_bend_above(g, bend, above);
  bounded_bend_below(g, bend, below);
  for (std::size_t f = 0; f < g.size(); ++f) {
    EXPECT_GE(above[f], g[f]);
    EXPECT_LE(below[f], g[f]);
  }
  for (const auto& z : {above, below}) {
    const Bend most = bends_of(z);
    EXPECT_LE(most.down, bend.down * (1.0 + 1e-9) + 1e-12);
    EXPECT_LE(most.up, bend.up * (1.0 + 1e-9) + 1e-12);
    EXPECT_GT(most.down, 0.9 * bend.down);
    EXPECT_GT(most.up, 0.9 * bend.up);
  }
}

TEST(GroundingEnvelope, AFasterFallHangsLessOverAStomp) {
  // A foot stamps 5 cm below the rest of the body for a tenth of a second at
  // 30 fps (g: how high the root must be, so the stamp is a hump): the root
  // rises over it and comes down again. Allowed to drop faster than it is
  // pushed up, it comes down sooner and hangs above g less, and the push
  // still bounds how it climbs.
  std::vector<double> g(61, 0.0);
  for (std::size_t f = 29; f <= 31; ++f) g[f] = 0.05;
  std::vector<double> gravity(61), faster(61);
  bounded_bend_above(g, even(9.0 / 900), gravity);
  bounded_bend_above(g, Bend{13.5 / 900, 9.0 / 900}, faster);
  double hang_gravity = 0.0, hang_faster = 0.0;
  for (std::size_t f = 0; f < g.size(); ++f) {
    EXPECT_GE(faster[f], g[f]);
    hang_gravity += gravity[f] - g[f], hang_faster += faster[f] - g[f];
  }
  EXPECT_LT(hang_faster, 0.5 * hang_gravity) << hang_faster << " against " << hang_gravity;
  EXPECT_LE(bends_of(faster).down, 13.5 / 900 * (1.0 + 1e-9));
  EXPECT_LE(bends_of(faster).up, 9.0 / 900 * (1.0 + 1e-9));
}

TEST(GroundingEnvelope, LongSongsKeepMillimetres) {
  // An hour at 30 fps: a f^2 is 4e5 by the end, the heights stay exact.
  std::vector<double> g(108000, 0.0), z(108000);
  g[100000] = 0.002;
  bounded_bend_above(g, even(0.01), z);
  EXPECT_EQ(z[50000], 0.0);
  EXPECT_GE(z[100000], 0.002);
  EXPECT_LT(z[100000], 0.003);
}

TEST(GroundingEnvelope, BadArguments) {
  std::vector<double> g(3), z(2);
  EXPECT_THROW(bounded_bend_above(g, even(0.1), z), std::invalid_argument);
  z.resize(3);
  EXPECT_THROW(bounded_bend_above(g, even(-0.1), z), std::invalid_argument);
  EXPECT_THROW(bounded_bend_above(g, Bend{0.1, -0.1}, z), std::invalid_argument);
  EXPECT_THROW(bounded_bend_below(g, Bend{-0.1, 0.1}, z), std::invalid_argument);
  EXPECT_THROW(limit_changes(g, 2, 0.1, z), std::invalid_argument);
}

TEST(GroundingLimit, ChangesAreBoundedInLength) {
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<double> v(2 * 1000), out(v.size());
  for (double& value : v) value = noise(random);
  const double a = 0.05;
  limit_changes(v, 2, a, out);
  for (std::size_t f = 1; f < 1000; ++f)
    EXPECT_LE(std::hypot(out[2 * f] - out[2 * f - 2], out[2 * f + 1] - out[2 * f - 1]),
              a * (1.0 + 1e-12));
}

TEST(GroundingLimit, SmoothVelocitiesPassAndStepsAreCentred) {
  std::vector<double> smooth(300), out(300);
  for (std::size_t f = 0; f < smooth.size(); ++f)
    smooth[f] = std::sin(static_cast<double>(f) / 30.0);
  limit_changes(smooth, 1, 0.05, out);
  for (std::size_t f = 0; f < smooth.size(); ++f) EXPECT_DOUBLE_EQ(out[f], smooth[f]);
  // A step from 0 to 1 becomes a ramp centred on it: neither late nor early.
  std::vector<double> step(100, 0.0), ramp(100);
  std::fill(step.begin() + 50, step.end(), 1.0);
  limit_changes(step, 1, 0.1, ramp);
  EXPECT_NEAR(ramp[49] + ramp[50], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(ramp[30], 0.0);
  EXPECT_DOUBLE_EQ(ramp[70], 1.0);
}

}  // namespace
}  // namespace dancevo::grounding
