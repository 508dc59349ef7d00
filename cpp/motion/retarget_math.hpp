#pragma once
// Small rotation helpers for the retargeting (quaternions as w, x, y, z).
#include <array>
#include <cmath>
#include <string_view>

#include "motion/retarget.hpp"

namespace dancevo::motion::rotation {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

inline Quaternion multiply(const Quaternion& a, const Quaternion& b) noexcept {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

inline Quaternion conjugate(const Quaternion& q) noexcept { return {q[0], -q[1], -q[2], -q[3]}; }

inline Quaternion axis_angle(std::size_t axis, double radians) noexcept {
  Quaternion q{std::cos(0.5 * radians), 0.0, 0.0, 0.0};
  q[1 + axis] = std::sin(0.5 * radians);
  return q;
}

inline Vec3 rotate(const Quaternion& q, const Vec3& v) noexcept {
  const Quaternion p = multiply(multiply(q, {0.0, v[0], v[1], v[2]}), conjugate(q));
  return {p[1], p[2], p[3]};
}

// Inline: the grounding turns every bone of every frame into a matrix.
inline Mat3 to_matrix(const Quaternion& q) noexcept {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}
// `m` must be a proper rotation (orthonormal, det +1).
Quaternion from_matrix(const Mat3& m) noexcept;
// The shortest-arc rotation taking unit vector `from` onto unit vector `to`;
// for opposite vectors, a half turn about `fallback_axis` (unit, across them).
Quaternion between(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) noexcept;
// Euler angles (X, Y, Z) of rotation `m` for Blender's `order` (axes in the order
// they apply), with the middle angle in [-pi/2, pi/2].
Vec3 euler_from_matrix(const Mat3& m, const std::array<std::size_t, 3>& order) noexcept;
// What euler_from_matrix reads its angles from, left unfound (the grounding
// compares them with limits without finding them): the middle angle's sine,
// and the (y, x) whose atan2 is the first angle and the last (away from gimbal
// lock). R = R_k R_j R_i for axes applied in the order i, j, k; `parity` is +1
// when (i, j, k) is a cyclic shift of (X, Y, Z) and -1 otherwise.
struct EulerSides {
  double sine = 0.0;
  std::array<double, 2> first{}, last{};
};
inline EulerSides euler_sides(const Mat3& m, const std::array<std::size_t, 3>& order) noexcept {
  const std::size_t i = order[0], j = order[1], k = order[2];
  const double parity = ((j + 3 - i) % 3 == 1) ? 1.0 : -1.0;
  const auto at = [&m](std::size_t row, std::size_t column) { return m[3 * row + column]; };
  return {-parity * at(k, i), {parity * at(k, j), at(k, k)}, {parity * at(j, i), at(i, i)}};
}
// "YXZ" -> {1, 0, 2}; false if `order` is not a permutation of XYZ.
bool parse_order(std::string_view order, std::array<std::size_t, 3>& axes) noexcept;

}  // namespace dancevo::motion::rotation
