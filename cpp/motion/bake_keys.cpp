#include "motion/bake_keys.hpp"

#include <stdexcept>

#include "common/parallel.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"
#include "motion/retarget_simplify.hpp"

namespace dancevo::motion {

namespace {

// How a bone's keys are measured against the bound, by its rotation mode.
KeyMeasure measure_for(const std::string& mode) {
  if (mode == "QUATERNION") return KeyError::quaternion_angle;
  KeyMeasure measure;
  if (rotation::parse_order(mode, measure.order)) measure.error = KeyError::euler_angle;
  return measure;  // AXIS_ANGLE: the largest component difference
}

void check(std::span<const double> quaternions, std::size_t frames,
           std::span<const std::string> modes, std::span<const std::size_t> allowed,
           double tolerance) {
  if (quaternions.size() != frames * modes.size() * 4)
    throw std::invalid_argument("quaternions hold " + std::to_string(quaternions.size()) +
                                " values, expected " + std::to_string(frames) + " frames x " +
                                std::to_string(modes.size()) + " bones x 4");
  if (!(tolerance >= 0.0)) throw std::invalid_argument("the error bound must be >= 0");
  if (allowed.empty()) throw std::invalid_argument("no frames to key");
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (allowed[i] >= frames)
      throw std::invalid_argument("frame " + std::to_string(allowed[i]) + " is not in the " +
                                  std::to_string(frames) + " frames of the dance");
    if (i > 0 && allowed[i] <= allowed[i - 1])
      throw std::invalid_argument("the frames to key must be increasing");
  }
  for (const auto& mode : modes) rotation_value_count(mode);  // throws for an unknown mode
}

BoneKeys bone_keys(std::span<const double> quaternions, std::size_t frames, std::size_t bones,
                   std::size_t bone, const std::string& mode, std::span<const std::size_t> allowed,
                   double tolerance) {
  // The bone's curve over every frame first: Euler and axis-angle values are
  // made continuous frame by frame, so that keying every k-th frame keys the
  // same values as keying every frame would.
  std::vector<double> own(frames * 4);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t i = 0; i < 4; ++i) own[f * 4 + i] = quaternions[(f * bones + bone) * 4 + i];
  const std::size_t width = rotation_value_count(mode);
  std::vector<double> values(frames * width);
  quaternions_to_mode(own, mode, values);

  std::vector<double> candidates(allowed.size() * width);
  for (std::size_t i = 0; i < allowed.size(); ++i)
    for (std::size_t c = 0; c < width; ++c)
      candidates[i * width + c] = values[allowed[i] * width + c];
  BoneKeys keys;
  keys.width = width;
  if (tolerance == 0.0) {
    keys.frames.assign(allowed.begin(), allowed.end());
    keys.values = std::move(candidates);
    return keys;
  }
  for (const std::size_t i : simplify_keys(candidates, width, measure_for(mode), tolerance)) {
    keys.frames.push_back(allowed[i]);
    keys.values.insert(keys.values.end(),
                       candidates.begin() + static_cast<std::ptrdiff_t>(i * width),
                       candidates.begin() + static_cast<std::ptrdiff_t>((i + 1) * width));
  }
  return keys;
}

}  // namespace

std::vector<BoneKeys> bake_keys(std::span<const double> quaternions, std::size_t frames,
                                std::span<const std::string> modes,
                                std::span<const std::size_t> allowed, double tolerance) {
  check(quaternions, frames, modes, allowed, tolerance);
  std::vector<BoneKeys> keys(modes.size());
  for_each_in_parallel(modes.size(), [&](std::size_t bone) {
    keys[bone] =
        bone_keys(quaternions, frames, modes.size(), bone, modes[bone], allowed, tolerance);
  });
  return keys;
}

}  // namespace dancevo::motion
