// What the bake keys: quaternions as Euler angles of every order (round trip,
// continuity), axis-angle, and fewer keys within an error bound.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"
#include "motion/retarget_simplify.hpp"
#include "retarget_rigs.hpp"

namespace dancevo::motion {
namespace {

using retarget_rigs::rotation_angle;
using retarget_rigs::unit;
using rotation::Vec3;

TEST(RetargetEuler, EveryOrderRoundTripsAndStaysContinuous) {
  for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    // A rotation turning steadily through more than a full turn about a tilted axis.
    std::vector<double> quaternions;
    for (int f = 0; f < 200; ++f) {
      const double angle = 0.05 * f;
      const Vec3 axis = unit({0.3, 0.8, 0.5});
      quaternions.insert(quaternions.end(),
                         {std::cos(angle / 2), std::sin(angle / 2) * axis[0],
                          std::sin(angle / 2) * axis[1], std::sin(angle / 2) * axis[2]});
    }
    std::vector<double> euler(200 * 3);
    quaternions_to_mode(quaternions, order, euler);
    for (int f = 0; f < 200; ++f) {
      const Quaternion back =
          quaternion_from_euler({euler[3 * f], euler[3 * f + 1], euler[3 * f + 2]}, order);
      const Quaternion want{quaternions[4 * f], quaternions[4 * f + 1], quaternions[4 * f + 2],
                            quaternions[4 * f + 3]};
      EXPECT_LT(rotation_angle(back, want), 1e-9) << order << " frame " << f;
      if (f > 0) {
        for (int a = 0; a < 3; ++a)
          EXPECT_LT(std::abs(euler[3 * f + a] - euler[3 * (f - 1) + a]), 0.5) << order << " " << f;
      }
    }
  }
}

TEST(RetargetEuler, QuaternionAndAxisAngleModes) {
  const std::vector<double> q{std::cos(0.3),   0.0, 0.0, std::sin(0.3),
                              -std::cos(0.31), 0.0, 0.0, -std::sin(0.31)};
  std::vector<double> out(8);
  quaternions_to_mode(q, "QUATERNION", out);
  EXPECT_GT(out[4], 0.0);  // sign flipped to follow the first frame
  quaternions_to_mode(q, "AXIS_ANGLE", out);
  EXPECT_NEAR(out[0], 0.6, 1e-12);
  EXPECT_NEAR(out[3], 1.0, 1e-12);
  EXPECT_NEAR(out[4], 0.62, 1e-12);
  EXPECT_THROW(rotation_value_count("XXY"), std::invalid_argument);
}

TEST(RetargetSimplify, KeptKeysStayWithinTheBound) {
  std::mt19937 random(6);
  std::normal_distribution<double> noise(0.0, 0.002);
  const std::size_t frames = 600;
  std::vector<double> samples(frames * 3);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t c = 0; c < 3; ++c)
      samples[3 * f + c] = std::sin(0.03 * f * (c + 1)) + noise(random);
  for (const double tolerance : {0.001, 0.01, 0.05}) {
    const auto kept = simplify_keys(samples, 3, KeyError::component, tolerance);
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), frames - 1);
    EXPECT_LT(kept.size(), frames);
    for (std::size_t i = 0; i + 1 < kept.size(); ++i)
      for (std::size_t s = kept[i] + 1; s < kept[i + 1]; ++s)
        EXPECT_LE(key_error(samples, 3, KeyError::component, kept[i], kept[i + 1], s), tolerance);
  }
  EXPECT_GT(simplify_keys(samples, 3, KeyError::component, 0.001).size(),
            simplify_keys(samples, 3, KeyError::component, 0.05).size());
  std::vector<double> line{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(simplify_keys(line, 1, KeyError::component, 0.0).size(), 2u);
}

TEST(RetargetSimplify, QuaternionAngleBound) {
  std::vector<double> samples;
  for (int f = 0; f < 300; ++f) {
    const double angle = std::sin(0.05 * f);
    samples.insert(samples.end(), {std::cos(angle / 2), std::sin(angle / 2), 0.0, 0.0});
  }
  const double tolerance = 0.5 * std::numbers::pi / 180.0;
  const auto kept = simplify_keys(samples, 4, KeyError::quaternion_angle, tolerance);
  EXPECT_LT(kept.size(), 100u);
  for (std::size_t i = 0; i + 1 < kept.size(); ++i)
    for (std::size_t s = kept[i] + 1; s < kept[i + 1]; ++s)
      EXPECT_LE(key_error(samples, 4, KeyError::quaternion_angle, kept[i], kept[i + 1], s),
                tolerance);
  EXPECT_THROW(simplify_keys(samples, 3, KeyError::quaternion_angle, 0.1), std::invalid_argument);
  EXPECT_THROW(simplify_keys(samples, 4, KeyError::component, -1.0), std::invalid_argument);
}

// Three Euler angles each within the bound can make a rotation further off than
// it: the Euler measure bounds the rotation itself, as a bake's option promises.
TEST(RetargetSimplify, EulerAngleBoundsTheRotationNotEachAngle) {
  std::vector<double> samples;
  for (int f = 0; f < 400; ++f) {
    const double t = 0.04 * f;
    samples.insert(samples.end(),
                   {0.9 * std::sin(t), 0.7 * std::sin(1.3 * t + 1), 1.1 * std::sin(0.7 * t)});
  }
  const double tolerance = 2.0 * std::numbers::pi / 180.0;
  const KeyMeasure yxz{KeyError::euler_angle, {1, 0, 2}};
  const auto kept = simplify_keys(samples, 3, yxz, tolerance);
  EXPECT_LT(kept.size(), 200u);
  double worst_rotation = 0.0;
  for (std::size_t i = 0; i + 1 < kept.size(); ++i)
    for (std::size_t s = kept[i] + 1; s < kept[i + 1]; ++s)
      worst_rotation =
          std::max(worst_rotation, key_error(samples, 3, yxz, kept[i], kept[i + 1], s));
  EXPECT_LE(worst_rotation, tolerance);
  // Bounding each angle instead lets the rotation stray beyond the bound.
  const auto per_angle = simplify_keys(samples, 3, KeyError::component, tolerance);
  double worst_of_per_angle = 0.0;
  for (std::size_t i = 0; i + 1 < per_angle.size(); ++i)
    for (std::size_t s = per_angle[i] + 1; s < per_angle[i + 1]; ++s)
      worst_of_per_angle = std::max(worst_of_per_angle,
                                    key_error(samples, 3, yxz, per_angle[i], per_angle[i + 1], s));
  EXPECT_GT(worst_of_per_angle, tolerance);
  EXPECT_THROW(simplify_keys(samples, 3, KeyMeasure{KeyError::euler_angle}, -1.0),
               std::invalid_argument);
  std::vector<double> four(8, 0.0);
  EXPECT_THROW(simplify_keys(four, 4, yxz, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::motion
