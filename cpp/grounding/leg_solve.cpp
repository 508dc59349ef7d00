// The leg solve (GROUNDING.md, "The leg solve"): the angles of a thigh, knee
// and ankle that put an ankle where it is sent, the foot along a direction,
// the thigh within its limits; and a leg posed from its angles.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "grounding/leg_geometry.hpp"
#include "grounding/planted_legs.hpp"
#include "grounding/twist_search.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

namespace {

namespace rotation = motion::rotation;
using motion::Quaternion;
using namespace leg_geometry;

// An entry of the thigh's turn c P + s Q as the twist t about the
// hip-to-ankle line goes round: the entries are quadratic in (c, s) =
// (cos t/2, sin t/2), so each is a + b cos t + c sin t, read off the turn at
// t = 0, 90 and 180 degrees.
struct Wave {
  double a = 0.0, b = 0.0, c = 0.0;
  double at(double cosine, double sine) const { return a + b * cosine + c * sine; }
};
Wave wave(double at_0, double at_90, double at_180) {
  const double a = 0.5 * (at_0 + at_180);
  return {a, 0.5 * (at_0 - at_180), at_90 - a};
}

// The sides the thigh's limits are read from (rotation::euler_sides) for
// every twist at once: a twist's are then a few products, not its turn's
// matrix (the search below tries some twenty twists a solve).
struct TwistSides {
  Wave sine;
  std::array<Wave, 2> first, last;  // (y, x)
  TwistSides(const Quaternion& p, const Quaternion& q, const std::array<std::size_t, 3>& order) {
    Quaternion r{};
    for (std::size_t n = 0; n < 4; ++n) r[n] = (p[n] + q[n]) * (0.5 * std::numbers::sqrt2);
    const rotation::EulerSides at_0 = rotation::euler_sides(rotation::to_matrix(p), order),
                               at_90 = rotation::euler_sides(rotation::to_matrix(r), order),
                               at_180 = rotation::euler_sides(rotation::to_matrix(q), order);
    sine = wave(at_0.sine, at_90.sine, at_180.sine);
    for (std::size_t k = 0; k < 2; ++k) {
      first[k] = wave(at_0.first[k], at_90.first[k], at_180.first[k]);
      last[k] = wave(at_0.last[k], at_90.last[k], at_180.last[k]);
    }
  }
  rotation::EulerSides at(const HalfTurn& h) const {
    const double cosine = h.c * h.c - h.s * h.s, sine_of = 2.0 * h.c * h.s;
    return {sine.at(cosine, sine_of),
            {first[0].at(cosine, sine_of), first[1].at(cosine, sine_of)},
            {last[0].at(cosine, sine_of), last[1].at(cosine, sine_of)}};
  }
};

}  // namespace

bool LegPlanter::thigh_within(const Leg& leg, const Quaternion& local) const {
  const auto m = rotation::to_matrix(local);
  if (!leg.fast_limits) {
    const Vec3 euler = rotation::euler_from_matrix(m, thigh_order_);
    for (std::size_t axis = 0; axis < 3; ++axis)
      if (euler[axis] < leg.low[axis] || euler[axis] > leg.high[axis]) return false;
    return true;
  }
  return sides_within(leg, rotation::euler_sides(m, thigh_order_));
}

bool LegPlanter::sides_within(const Leg& leg, const rotation::EulerSides& sides) const {
  // The angles as rotation::euler_from_matrix finds them, compared without
  // finding them: the middle one is asin(sine) (its sine against the
  // limits' sines), the outer ones atan2(y, x) with every limit within 90
  // degrees (x > 0 and y against tan(limit) x).
  if (sides.sine < leg.low_sine || sides.sine > leg.high_sine) return false;
  const auto outer = [&](std::size_t axis, const std::array<double, 2>& yx) {
    const auto [y, x] = yx;
    return x > 0.0 && y >= leg.low_tangent[axis] * x && y <= leg.high_tangent[axis] * x;
  };
  return outer(thigh_order_[0], sides.first) && outer(thigh_order_[2], sides.last);
}

double LegPlanter::thigh_excess(const Leg& leg, const Quaternion& local) const {
  const auto m = rotation::to_matrix(local);
  if (!leg.fast_limits) {
    const Vec3 euler = rotation::euler_from_matrix(m, thigh_order_);
    double excess = 0.0;
    for (std::size_t axis = 0; axis < 3; ++axis)
      excess += std::max({0.0, leg.low[axis] - euler[axis], euler[axis] - leg.high[axis]});
    return excess;
  }
  return sides_excess(leg, rotation::euler_sides(m, thigh_order_));
}

double LegPlanter::sides_excess(const Leg& leg, const rotation::EulerSides& sides) const {
  // As sides_within reads the angles, without finding them: the middle one
  // by its sine, each outer one by a pseudo-angle that grows with it over the
  // whole turn (its sine out to 90 degrees, then 2 less the sine), compared
  // with the limits' sines.
  const auto outer = [&](std::size_t axis, const std::array<double, 2>& yx) {
    const auto [y, x] = yx;
    const double r = std::sqrt(x * x + y * y);
    const double s = r > 0.0 ? y / r : 0.0;
    const double pseudo = x >= 0.0 ? s : std::copysign(2.0, y) - s;
    return std::max({0.0, leg.low_outer_sine[axis] - pseudo, pseudo - leg.high_outer_sine[axis]});
  };
  return std::max({0.0, leg.low_sine - sides.sine, sides.sine - leg.high_sine}) +
         outer(thigh_order_[0], sides.first) + outer(thigh_order_[2], sides.last);
}

bool LegPlanter::solve(const Leg& leg, const Quaternion& thigh, const Quaternion& hips,
                       const double* row, const Vec3& hip, const Vec3& ankle, const Vec3& pointing,
                       LegPose& out) const {
  const Vec3 reach = minus(ankle, hip);
  const double distance = length(reach);
  if (distance < 1e-6) return false;
  const Vec3 toward = scaled(reach, 1.0 / distance);
  // The knee from the distance (law of cosines), within its limits.
  const double l1 = leg.thigh_length, l2 = leg.shin_length;
  const auto& knee_channel = map_.channels[leg.shin_pitch];
  const double cosine =
      std::clamp((distance * distance - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const double knee =
      std::clamp(std::acos(cosine) * kDegrees, knee_channel.min_degrees, knee_channel.max_degrees);
  // The danced leg with that knee, swung about the hip onto the target, then
  // twisted about the hip-to-target line to keep the foot's direction.
  const Quaternion knee_turn = about(leg.shin_pitch_axis, knee / kDegrees);
  const Quaternion shin = rotation::multiply(thigh, knee_turn);
  const Vec3 ankle_now = plus(plus(hip, rotation::rotate(thigh, leg.thigh_to_shin)),
                              rotation::rotate(shin, leg.shin_to_foot));
  const Vec3 from = minus(ankle_now, hip);
  const Quaternion swing = rotation::between(scaled(from, 1.0 / length(from)), toward,
                                             rotation::rotate(thigh, {1.0, 0.0, 0.0}));
  const double foot_danced = row[leg.foot_pitch] / kDegrees;
  const Quaternion foot = rotation::multiply(shin, about(leg.foot_pitch_axis, foot_danced));
  const Vec3 swung_foot = rotation::rotate(rotation::multiply(swing, foot), leg.foot_direction);
  // Every turn of the thigh about the hip-to-target line keeps the ankle on
  // the target; the one wanted keeps the foot's direction. Where that one
  // takes the thigh past its limits (clamping its angles would move the
  // ankle off the target), the nearest turn about the line within them is
  // taken instead, the foot's direction then kept as nearly as it can be.
  const Quaternion to_thigh =
      rotation::multiply(rotation::conjugate(leg.thigh_rest), rotation::conjugate(hips));
  // The thigh turned by `t` about the line (unit u) is (c + s u) T with
  // (c, s) = (cos t/2, sin t/2), T = swing W_thigh, so its turn in its rest
  // axes is c P + s Q: one sine and cosine a trial turn, no products.
  const Quaternion turned = rotation::multiply(swing, thigh);
  const Quaternion along = rotation::multiply({0.0, toward[0], toward[1], toward[2]}, turned);
  const Quaternion p = rotation::multiply(rotation::multiply(to_thigh, turned), leg.thigh_rest);
  const Quaternion q = rotation::multiply(rotation::multiply(to_thigh, along), leg.thigh_rest);
  const auto local_at = [&](double c, double s) {
    return Quaternion{c * p[0] + s * q[0], c * p[1] + s * q[1], c * p[2] + s * q[2],
                      c * p[3] + s * q[3]};
  };
  // A twist is carried as its half-angle's (cos, sin), the pair the thigh's
  // turn is made of: the wanted one from the foot's directions by the
  // half-angle formulas, each step a turn of the last by the step, each
  // halving the normalised sum of the two ends (the ends are a step apart):
  // no sine, cosine or arc tangent in the search.
  const bool keeps_direction = dot(pointing, pointing) > 0.0;
  const HalfTurn wanted =
      keeps_direction ? half_turn_about(toward, swung_foot, pointing) : HalfTurn{};
  // The leg's angles for `twist`, clamped to their limits, into `solved`, with
  // where they put the ankle, the thigh and the foot.
  const auto finish = [&](const HalfTurn& twist, LegPose& solved) {
    Quaternion new_thigh{};
    for (std::size_t n = 0; n < 4; ++n) new_thigh[n] = twist.c * turned[n] + twist.s * along[n];
    const Vec3 euler =
        rotation::euler_from_matrix(rotation::to_matrix(local_at(twist.c, twist.s)), thigh_order_);
    const Quaternion new_shin = rotation::multiply(new_thigh, knee_turn);
    // The ankle brings the foot's direction back (about the foot's own pitch axis).
    const Vec3 foot_axis = rotation::rotate(new_shin, leg.foot_pitch_axis);
    const Vec3 foot_rest_direction = rotation::rotate(new_shin, leg.foot_direction);
    const double foot_pitch = keeps_direction
                                  ? angle_about(foot_axis, foot_rest_direction, pointing) * kDegrees
                                  : row[leg.foot_pitch];
    solved.angles = {{{leg.thigh_pitch, euler[0] * kDegrees},
                      {leg.thigh_heading, euler[1] * kDegrees},
                      {leg.thigh_roll, euler[2] * kDegrees},
                      {leg.shin_pitch, knee},
                      {leg.foot_pitch, foot_pitch}}};
    bool thigh_clamped = false;
    for (std::size_t k = 0; k < solved.angles.size(); ++k) {
      auto& [c, angle] = solved.angles[k];
      const double clamped =
          std::clamp(angle, map_.channels[c].min_degrees, map_.channels[c].max_degrees);
      if (k < 3 && clamped != angle) thigh_clamped = true;
      angle = clamped;
    }
    // Where the clamped angles put the foot (the limits may keep it short);
    // the thigh and shin as solved when the thigh was within its limits (the
    // knee was clamped before it was turned).
    if (thigh_clamped) {
      pose_leg(leg, hips, hip, solved);
      return;
    }
    solved.thigh = new_thigh;
    solved.foot = rotation::multiply(
        new_shin, about(leg.foot_pitch_axis, solved.angles[4].second / kDegrees));
    solved.ankle = plus(plus(hip, rotation::rotate(new_thigh, leg.thigh_to_shin)),
                        rotation::rotate(new_shin, leg.shin_to_foot));
  };
  HalfTurn twist = wanted;
  if (!thigh_within(leg, local_at(wanted.c, wanted.s))) {
    // The search reads each twist's sides off their waves (TwistSides) where
    // the limits allow the fast comparison, else its turn's angles.
    const std::optional<TwistSides> waves =
        leg.fast_limits ? std::optional<TwistSides>(std::in_place, p, q, thigh_order_)
                        : std::nullopt;
    const auto within_at = [&](const HalfTurn& h) {
      return waves ? sides_within(leg, waves->at(h)) : thigh_within(leg, local_at(h.c, h.s));
    };
    if (const auto within = twist_search::nearest_within(wanted, within_at)) {
      twist = *within;
    } else {
      // No turn is within them: the angles are clamped, which moves the
      // ankle off the target, by little or by much, so the turn whose clamped
      // leg puts it nearest is taken (twist_search::nearest_ankle). Keeping
      // the wanted turn and clamping its angles flipped the leg where the
      // frames before had found a turn within the limits (a point of the leg
      // changing its velocity by 62 m/s in a frame); the turn going least past
      // them flipped it too, between two turns far apart whose clamped legs
      // put a held foot a metre apart (GROUNDING.md, "The leg solve").
      const auto excess_at = [&](const HalfTurn& h) {
        return waves ? sides_excess(leg, waves->at(h)) : thigh_excess(leg, local_at(h.c, h.s));
      };
      LegPose trial;
      twist_search::nearest_ankle(
          wanted, excess_at,
          [&](const HalfTurn& h) {
            finish(h, trial);
            return length(minus(trial.ankle, ankle));
          },
          [&] { out = trial; });
      return true;
    }
  }
  finish(twist, out);
  return true;
}

void LegPlanter::pose_leg(const Leg& leg, const Quaternion& hips, const Vec3& hip,
                          LegPose& pose) const {
  const std::array<double, 3> euler{pose.angles[0].second / kDegrees,
                                    pose.angles[1].second / kDegrees,
                                    pose.angles[2].second / kDegrees};
  pose.thigh = rotation::multiply(
      rotation::multiply(hips, leg.thigh_rest),
      rotation::multiply(motion::quaternion_from_euler(euler, map_.rotation_mode),
                         rotation::conjugate(leg.thigh_rest)));
  const Quaternion shin =
      rotation::multiply(pose.thigh, about(leg.shin_pitch_axis, pose.angles[3].second / kDegrees));
  pose.foot =
      rotation::multiply(shin, about(leg.foot_pitch_axis, pose.angles[4].second / kDegrees));
  pose.ankle = plus(plus(hip, rotation::rotate(pose.thigh, leg.thigh_to_shin)),
                    rotation::rotate(shin, leg.shin_to_foot));
}

}  // namespace dancevo::grounding
