#pragma once
// Fewer keys within an error bound: which frames of a bone's rotation curves to
// keep so that LINEAR interpolation between the kept keys stays within
// `tolerance` of every dropped frame (Ramer-Douglas-Peucker on the frame axis).
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace dancevo::motion {

// How the error of an interpolated sample is measured.
enum class KeyError {
  component,         // the largest difference of any one value
  quaternion_angle,  // the angle between the interpolated (normalised) and the true rotation
  euler_angle        // the angle between the rotation of the interpolated Euler angles and the
                     // true one: Blender interpolates each angle on its own, so that a bound on
                     // each angle would not bound the rotation (three errors add up)
};

struct KeyMeasure {
  // A KeyError alone measures Euler angles in Blender's default order, XYZ.
  KeyMeasure(KeyError kind = KeyError::component,  // NOLINT: a KeyError is a measure
             std::array<std::size_t, 3> axes = {0, 1, 2})
      : error(kind), order(axes) {}
  KeyError error;
  std::array<std::size_t, 3> order;  // euler_angle: the axes in the order they apply
};

// samples: frames x width, row-major, one bone's values per frame (width 4 and
// (w, x, y, z) for quaternion_angle, width 3 and (X, Y, Z) radians for
// euler_angle). Returns the frame indices to key, increasing, always the first
// and the last. tolerance >= 0 (0 keeps every frame that is not exactly on the
// line through its neighbours' keys).
std::vector<std::size_t> simplify_keys(std::span<const double> samples, std::size_t width,
                                       KeyMeasure measure, double tolerance);

// The error measure itself, for one frame: the value between keys a and b
// (frame indices) at frame s, against the sample at s.
double key_error(std::span<const double> samples, std::size_t width, KeyMeasure measure,
                 std::size_t a, std::size_t b, std::size_t s);

}  // namespace dancevo::motion
