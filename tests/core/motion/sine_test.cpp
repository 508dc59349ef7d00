// The vectorisable sine against the standard library's.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "motion/sine.hpp"

namespace dancevo::motion {
namespace {

// The reduction x - n pi carries the rounding of x itself, so the allowed error
// grows with |x|: a few units in the last place of x.
double tolerance(double x) { return 4e-16 * (1.0 + std::abs(x)); }

TEST(MotionSine, MatchesStdSinOverADancesPhases) {
  double worst = 0.0;
  for (double x = -3000.0; x <= 3000.0; x += 0.0137) {
    const double error = std::abs(detail::vectorizable_sine(x) - std::sin(x));
    ASSERT_LE(error, tolerance(x)) << "x = " << x;
    worst = std::max(worst, error / tolerance(x));
  }
  RecordProperty("worst_error_over_tolerance", std::to_string(worst));
}

TEST(MotionSine, IsExactWhereTheSineIsKnown) {
  EXPECT_EQ(detail::vectorizable_sine(0.0), 0.0);
  for (int k = -2000; k <= 2000; ++k) {
    const double quarter = k * (std::numbers::pi / 2);
    const double expected = (k % 2 == 0) ? 0.0 : ((k % 4 + 4) % 4 == 1 ? 1.0 : -1.0);
    EXPECT_NEAR(detail::vectorizable_sine(quarter), expected, tolerance(quarter)) << "k = " << k;
  }
  EXPECT_NEAR(detail::vectorizable_sine(std::numbers::pi / 6), 0.5, 1e-16);
  EXPECT_NEAR(detail::vectorizable_sine(-std::numbers::pi / 6), -0.5, 1e-16);
}

TEST(MotionSine, IsOddAndPeriodic) {
  for (double x = 0.0; x < 50.0; x += 0.31) {
    EXPECT_EQ(detail::vectorizable_sine(-x), -detail::vectorizable_sine(x)) << x;
    EXPECT_NEAR(detail::vectorizable_sine(x + 2 * std::numbers::pi), detail::vectorizable_sine(x),
                tolerance(x + 7));
  }
}

}  // namespace
}  // namespace dancevo::motion
