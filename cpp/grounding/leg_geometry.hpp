#pragma once
// The vector and turn arithmetic the legs are planted with (planted_legs.cpp)
// and solved with (leg_solve.cpp): small, inline, for those two files alone.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "grounding/body.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding::leg_geometry {

using motion::Quaternion;

inline constexpr double kDegrees = 180.0 / std::numbers::pi;

inline Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 plus(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double length(const Vec3& v) { return std::sqrt(dot(v, v)); }
inline Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }
// `a` moved the share `t` of the way to `b`.
inline Vec3 toward(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
// The direction the share `t` of the way from unit `a` to unit `b` (their
// blend, normalised); `b` halfway between opposite directions, where there is
// none.
inline Vec3 direction_toward(const Vec3& a, const Vec3& b, double t) {
  const Vec3 v = toward(a, b, t);
  const double norm = length(v);
  return norm > 1e-9 ? scaled(v, 1.0 / norm) : b;
}

// The turn about unit axis `axis` by `radians`.
inline Quaternion about(const Vec3& axis, double radians) {
  const double s = std::sin(0.5 * radians);
  return {std::cos(0.5 * radians), s * axis[0], s * axis[1], s * axis[2]};
}

// The turn about unit `axis` from a to b, both seen across the axis, as the
// cosine and sine sides (x, y) of its angle, unnormalised; (1, 0), no turn,
// when either lies along the axis.
inline std::array<double, 2> turn_sides_about(const Vec3& axis, const Vec3& a, const Vec3& b) {
  const Vec3 pa = minus(a, scaled(axis, dot(a, axis))), pb = minus(b, scaled(axis, dot(b, axis)));
  if (length(pa) < 1e-9 || length(pb) < 1e-9) return {1.0, 0.0};
  return {dot(pa, pb), dot(axis, cross(pa, pb))};
}

// That turn's signed angle.
inline double angle_about(const Vec3& axis, const Vec3& a, const Vec3& b) {
  const auto [x, y] = turn_sides_about(axis, a, b);
  return std::atan2(y, x);
}

// That turn as its half-angle's (cos, sin) (the half in (-90, 90] degrees),
// from the angle's own cosine by the half-angle formulas.
struct HalfTurn {
  double c = 1.0, s = 0.0;
};
inline HalfTurn half_turn_about(const Vec3& axis, const Vec3& a, const Vec3& b) {
  const auto [x, y] = turn_sides_about(axis, a, b);
  const double r = std::hypot(x, y);
  if (r == 0.0) return {};
  const double cosine = std::clamp(x / r, -1.0, 1.0);
  return {std::sqrt(0.5 * (1.0 + cosine)), std::copysign(std::sqrt(0.5 * (1.0 - cosine)), y)};
}

}  // namespace dancevo::grounding::leg_geometry
