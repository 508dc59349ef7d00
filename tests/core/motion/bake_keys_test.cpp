// Every bone's keys in one call (motion/bake_keys.hpp): the same keys as
// converting and simplifying each bone alone, every mode, and its bad inputs.
#include "motion/bake_keys.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"
#include "motion/retarget_simplify.hpp"
#include "retarget_rigs.hpp"

namespace dancevo::motion {
namespace {

constexpr std::size_t kFrames = 240;
const std::vector<std::string> kModes{"QUATERNION", "XYZ", "YXZ", "AXIS_ANGLE", "ZXY"};

// frames x bones x 4: each bone turning about its own tilted axis, at its own
// changing speed, so that some stretches are nearly linear and others are not.
std::vector<double> turning_bones() {
  std::vector<double> q;
  for (std::size_t f = 0; f < kFrames; ++f)
    for (std::size_t b = 0; b < kModes.size(); ++b) {
      const double t = static_cast<double>(f) / 30.0;
      const double angle = 1.3 * std::sin(0.7 * t * static_cast<double>(b + 1)) + 0.2 * t;
      const auto axis = retarget_rigs::unit({0.2 + 0.1 * static_cast<double>(b), 0.9, 0.4});
      q.insert(q.end(), {std::cos(angle / 2), std::sin(angle / 2) * axis[0],
                         std::sin(angle / 2) * axis[1], std::sin(angle / 2) * axis[2]});
    }
  return q;
}

// One bone's curve over every frame, as quaternions_to_mode gives it.
std::vector<double> alone(const std::vector<double>& q, std::size_t bone) {
  std::vector<double> own;
  for (std::size_t f = 0; f < kFrames; ++f)
    for (std::size_t i = 0; i < 4; ++i) own.push_back(q[(f * kModes.size() + bone) * 4 + i]);
  std::vector<double> values(kFrames * rotation_value_count(kModes[bone]));
  quaternions_to_mode(own, kModes[bone], values);
  return values;
}

std::vector<std::size_t> every(std::size_t step) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < kFrames; f += step) frames.push_back(f);
  if (frames.back() != kFrames - 1) frames.push_back(kFrames - 1);
  return frames;
}

TEST(BakeKeys, WithoutABoundEveryAllowedFrameKeysEachBonesOwnCurve) {
  const auto q = turning_bones();
  const auto allowed = every(3);
  const auto keys = bake_keys(q, kFrames, kModes, allowed, 0.0);
  ASSERT_EQ(keys.size(), kModes.size());
  for (std::size_t b = 0; b < kModes.size(); ++b) {
    const auto values = alone(q, b);
    const std::size_t width = rotation_value_count(kModes[b]);
    EXPECT_EQ(keys[b].width, width);
    EXPECT_EQ(keys[b].frames, allowed) << kModes[b];
    for (std::size_t i = 0; i < allowed.size(); ++i)
      for (std::size_t c = 0; c < width; ++c)
        EXPECT_EQ(keys[b].values[i * width + c], values[allowed[i] * width + c]) << kModes[b];
  }
}

TEST(BakeKeys, WithABoundEachBoneKeepsWhatItsModesMeasureNeeds) {
  const auto q = turning_bones();
  const auto allowed = every(1);
  const double bound = 1.0 * std::numbers::pi / 180.0;
  const auto keys = bake_keys(q, kFrames, kModes, allowed, bound);
  for (std::size_t b = 0; b < kModes.size(); ++b) {
    const auto values = alone(q, b);
    const std::size_t width = rotation_value_count(kModes[b]);
    KeyMeasure measure = KeyError::component;  // AXIS_ANGLE
    if (kModes[b] == "QUATERNION") measure = KeyError::quaternion_angle;
    if (rotation::parse_order(kModes[b], measure.order)) measure.error = KeyError::euler_angle;
    EXPECT_EQ(keys[b].frames, simplify_keys(values, width, measure, bound)) << kModes[b];
    EXPECT_LT(keys[b].frames.size(), kFrames / 2) << kModes[b] << ": the bound drops keys";
    EXPECT_EQ(keys[b].values.size(), keys[b].frames.size() * width);
    for (std::size_t i = 0; i < keys[b].frames.size(); ++i)
      EXPECT_EQ(keys[b].values[i * width], values[keys[b].frames[i] * width]);
  }
}

TEST(BakeKeys, BadInputsAreRefusedSayingWhat) {
  const auto q = turning_bones();
  const auto allowed = every(1);
  const auto problem = [&](auto call) {
    try {
      call();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  std::vector<std::string> modes = kModes;
  modes[2] = "SIDEWAYS";
  EXPECT_NE(problem([&] { bake_keys(q, kFrames, modes, allowed, 0.0); }), "no error");
  EXPECT_NE(problem([&] { bake_keys(q, kFrames, kModes, allowed, -1.0); }).find(">= 0"),
            std::string::npos);
  EXPECT_NE(problem([&] { bake_keys(q, kFrames + 1, kModes, allowed, 0.0); }).find("expected"),
            std::string::npos);
  const std::vector<std::size_t> outside{0, kFrames};
  EXPECT_NE(problem([&] { bake_keys(q, kFrames, kModes, outside, 0.0); }).find("not in the"),
            std::string::npos);
  const std::vector<std::size_t> backwards{5, 3};
  EXPECT_NE(problem([&] { bake_keys(q, kFrames, kModes, backwards, 0.0); }).find("increasing"),
            std::string::npos);
  EXPECT_NE(problem([&] { bake_keys(q, kFrames, kModes, {}, 0.0); }).find("no frames"),
            std::string::npos);
}

}  // namespace
}  // namespace dancevo::motion
