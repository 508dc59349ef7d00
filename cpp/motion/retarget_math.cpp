#include "motion/retarget_math.hpp"

#include <algorithm>

namespace dancevo::motion::rotation {

Quaternion from_matrix(const Mat3& m) noexcept {
  // Shepperd's method: divide by the largest of the four candidates, which is
  // never small for a rotation matrix, so no branch loses precision.
  const double trace = m[0] + m[4] + m[8];
  Quaternion q{};
  if (trace > std::max({m[0], m[4], m[8]})) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * s, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0] - m[4] - m[8]);
    q = {(m[7] - m[5]) / s, 0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] >= m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[4] - m[0] - m[8]);
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[8] - m[0] - m[4]);
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s};
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= norm;
  if (q[0] < 0.0)
    for (double& c : q) c = -c;
  return q;
}

Quaternion between(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) noexcept {
  const double dot = from[0] * to[0] + from[1] * to[1] + from[2] * to[2];
  if (dot < -1.0 + 1e-12) return {0.0, fallback_axis[0], fallback_axis[1], fallback_axis[2]};
  const Vec3 axis{from[1] * to[2] - from[2] * to[1], from[2] * to[0] - from[0] * to[2],
                  from[0] * to[1] - from[1] * to[0]};
  // q = (1 + dot, axis) normalised is the half-angle rotation from `from` to `to`.
  Quaternion q{1.0 + dot, axis[0], axis[1], axis[2]};
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= norm;
  return q;
}

Vec3 euler_from_matrix(const Mat3& m, const std::array<std::size_t, 3>& order) noexcept {
  // (euler_sides, in the header, has the matrix entries each angle comes from.)
  const std::size_t i = order[0], j = order[1], k = order[2];
  const double parity = ((j + 3 - i) % 3 == 1) ? 1.0 : -1.0;
  const auto at = [&m](std::size_t row, std::size_t column) { return m[3 * row + column]; };
  const EulerSides sides = euler_sides(m, order);
  Vec3 angles{};
  const double sine = std::clamp(sides.sine, -1.0, 1.0);
  angles[j] = std::asin(sine);
  if (std::abs(sine) < 1.0 - 1e-12) {
    angles[i] = std::atan2(sides.first[0], sides.first[1]);
    angles[k] = std::atan2(sides.last[0], sides.last[1]);
  } else {  // gimbal lock: only the sum (or difference) of the outer angles is known
    angles[i] = std::atan2(-parity * at(j, k), at(j, j));
    angles[k] = 0.0;
  }
  return angles;
}

bool parse_order(std::string_view order, std::array<std::size_t, 3>& axes) noexcept {
  if (order.size() != 3) return false;
  std::array<bool, 3> seen{};
  for (std::size_t n = 0; n < 3; ++n) {
    const char letter = order[n];
    if (letter < 'X' || letter > 'Z') return false;
    axes[n] = static_cast<std::size_t>(letter - 'X');
    if (seen[axes[n]]) return false;
    seen[axes[n]] = true;
  }
  return true;
}

}  // namespace dancevo::motion::rotation
