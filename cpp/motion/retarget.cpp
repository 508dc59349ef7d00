#include "motion/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/errors.hpp"
#include "motion/retarget_math.hpp"
#include "motion/sine.hpp"

namespace dancevo::motion {

namespace {

using rotation::Mat3;
using rotation::Vec3;

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

Vec3 normalised(const Vec3& v) {
  const double n = std::hypot(v[0], v[1], v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Mat3 from_columns(const Vec3& x, const Vec3& y, const Vec3& z) {
  return {x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]};
}

}  // namespace

// The rest matrix Blender handed over, made exactly orthonormal (Y kept, Z
// made square to it), or an InputError when it is not close to a rotation.
Quaternion rest_orientation(const std::array<double, 9>& m, const std::string& bone,
                            const std::filesystem::path& source) {
  const Vec3 x{m[0], m[3], m[6]}, y{m[1], m[4], m[7]}, z{m[2], m[5], m[8]};
  for (const double value : m)
    if (!std::isfinite(value))
      throw InputError(source, "bone \"" + bone + "\": rest is not finite");
  const double det = dot(x, cross(y, z));
  const double lengths[] = {std::hypot(x[0], x[1], x[2]), std::hypot(y[0], y[1], y[2]),
                            std::hypot(z[0], z[1], z[2])};
  const bool unit = std::all_of(std::begin(lengths), std::end(lengths),
                                [](double l) { return std::abs(l - 1.0) < 1e-3; });
  if (!unit || std::abs(dot(x, y)) > 1e-3 || std::abs(dot(y, z)) > 1e-3 || det < 0.9)
    throw InputError(source, "bone \"" + bone +
                                 "\": its rest is not a rotation (scaled, sheared or mirrored "
                                 "armature? apply the object's scale first)");
  const Vec3 yy = normalised(y);
  const double along = dot(z, yy);
  const Vec3 zz = normalised({z[0] - along * yy[0], z[1] - along * yy[1], z[2] - along * yy[2]});
  return rotation::from_matrix(from_columns(cross(yy, zz), yy, zz));
}

Quaternion dancer_bone_rest(const Bone& bone) {
  const Vec3 y = normalised(
      {bone.tail[0] - bone.head[0], bone.tail[1] - bone.head[1], bone.tail[2] - bone.head[2]});
  const double along = dot(bone.z_axis, y);
  const Vec3 z = normalised({bone.z_axis[0] - along * y[0], bone.z_axis[1] - along * y[1],
                             bone.z_axis[2] - along * y[2]});
  return rotation::from_matrix(from_columns(cross(y, z), y, z));
}

Quaternion quaternion_from_euler(const std::array<double, 3>& radians, std::string_view order) {
  std::array<std::size_t, 3> axes{};
  if (!rotation::parse_order(order, axes))
    throw std::invalid_argument("not an Euler order: " + std::string(order));
  Quaternion q{1.0, 0.0, 0.0, 0.0};
  for (const std::size_t axis : axes)
    q = rotation::multiply(rotation::axis_angle(axis, radians[axis]), q);
  return q;
}

Retargeter::Retargeter(const ChannelMap& body, const BoneMap& map,
                       std::span<const TargetRest> rests, const std::filesystem::path& source,
                       double facing_degrees) {
  if (!std::isfinite(facing_degrees))
    throw InputError(source, "the facing angle is not a finite number");
  // Seen from the dancer's space, a target facing `facing_degrees` is turned
  // back by that angle about +Z: its rests are brought into the dancer's facing,
  // and the local rotations computed there turn it the same way in its own.
  const Quaternion unturn = rotation::axis_angle(2, -facing_degrees * kRadiansPerDegree);
  std::array<std::size_t, 3> euler_order{};  // axes in the order they apply
  if (!rotation::parse_order(body.rotation_mode, euler_order))
    throw InputError(source, "channel map rotation_mode \"" + body.rotation_mode + "\" is invalid");
  for (const Bone& bone : body.bones) {
    dancer_rest_.push_back(dancer_bone_rest(bone));
    dancer_parent_.push_back(bone.parent.empty() ? -1
                                                 : static_cast<int>(*body.bone_index(bone.parent)));
  }
  names_ = map.target_bones();
  if (rests.size() != names_.size())
    throw InputError(source, "the map drives " + std::to_string(names_.size()) + " bones but " +
                                 std::to_string(rests.size()) + " rests were given");
  // Which channel turns which dancer bone about which axis, and how: a target's
  // rows, or a dancer bone's own clamped channels when no target takes it.
  struct Turning {
    std::size_t channel, bone, axis;
    double sign, min_degrees, max_degrees;
  };
  std::vector<Turning> turning;
  std::vector<bool> driven(dancer_rest_.size(), false);
  for (std::size_t t = 0; t < names_.size(); ++t) {
    Target target;
    target.rest =
        rotation::multiply(unturn, rest_orientation(rests[t].rotation, names_[t], source));
    target.ancestor = rests[t].ancestor;
    if (target.ancestor < -1 || target.ancestor >= static_cast<int>(names_.size()) ||
        target.ancestor == static_cast<int>(t))
      throw InputError(source, "bone \"" + names_[t] + "\": ancestor index " +
                                   std::to_string(target.ancestor) + " is not another mapped bone");
    for (std::size_t c = 0; c < map.channels.size(); ++c) {
      const BoneMapChannel& row = map.channels[c];
      if (row.bone != names_[t]) continue;
      target.dancer_bone = *body.bone_index(body.channels[c].bone);
      turning.push_back({c, target.dancer_bone, row.axis, static_cast<double>(row.sign),
                         row.min_degrees, row.max_degrees});
    }
    driven[target.dancer_bone] = true;
    target.alignment = {1.0, 0.0, 0.0, 0.0};
    if (map.aligns_to_dancer(names_[t])) {
      const Vec3 from = rotation::rotate(target.rest, {0.0, 1.0, 0.0});
      const Vec3 to = rotation::rotate(dancer_rest_[target.dancer_bone], {0.0, 1.0, 0.0});
      const Vec3 across = rotation::rotate(target.rest, {1.0, 0.0, 0.0});
      target.alignment = rotation::between(from, to, across);
      target.aligned = target.alignment != Quaternion{1.0, 0.0, 0.0, 0.0};
    }
    targets_.push_back(std::move(target));
  }
  for (std::size_t c = 0; c < body.channels.size(); ++c) {
    const Channel& channel = body.channels[c];
    const std::size_t k = *body.bone_index(channel.bone);
    if (!driven[k])
      turning.push_back(
          {c, k, euler_index(channel.axis), 1.0, channel.min_degrees, channel.max_degrees});
  }
  // One slot per (dancer bone, axis) that something turns, bone by bone in the
  // Euler order, each axis already turned by the bone's rest.
  for (std::size_t k = 0; k < dancer_rest_.size(); ++k) {
    first_slot_.push_back(slots_.size());
    first_row_.push_back(rows_.size());
    for (const std::size_t axis : euler_order) {
      const bool used = std::any_of(turning.begin(), turning.end(), [&](const Turning& turn) {
        return turn.bone == k && turn.axis == axis;
      });
      if (!used) continue;
      Vec3 unit{};
      unit[axis] = 1.0;
      const std::size_t slot = slots_.size();
      slots_.push_back({k, rotation::rotate(dancer_rest_[k], unit)});
      for (const Turning& turn : turning)
        if (turn.bone == k && turn.axis == axis)
          rows_.push_back({turn.channel, slot, turn.sign, turn.min_degrees, turn.max_degrees});
    }
  }
  first_slot_.push_back(slots_.size());
  first_row_.push_back(rows_.size());
  // An ancestor chain must end: a cycle would mean the hierarchy handed over is wrong.
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    int at = targets_[t].ancestor;
    for (std::size_t steps = 0; at >= 0;
         ++steps, at = targets_[static_cast<std::size_t>(at)].ancestor)
      if (steps > targets_.size())
        throw InputError(source, "bone \"" + names_[t] + "\": its ancestors form a cycle");
  }
}

void Retargeter::dancer_turns(const double* frame_degrees, Scratch& scratch,
                              std::size_t from_bone) const {
  const std::size_t slots = slots_.size(), from_slot = first_slot_[from_bone];
  scratch.half_angles.resize(slots);
  scratch.sines.resize(slots);
  scratch.cosines.resize(slots);
  scratch.dancer_world.resize(dancer_rest_.size());
  double* const half = scratch.half_angles.data();
  std::fill(half + from_slot, half + slots, 0.0);
  // The rows of the slots from from_slot on are the rows from first_row_[from_bone] on.
  for (auto r = rows_.begin() + static_cast<std::ptrdiff_t>(first_row_[from_bone]);
       r != rows_.end(); ++r)
    half[r->slot] += 0.5 * r->sign *
                     std::clamp(frame_degrees[r->channel], r->min_degrees, r->max_degrees) *
                     kRadiansPerDegree;
  // Branch-free sines the compiler vectorises: std::sin and std::cos of every
  // slot would cost more than all the quaternion products below.
  double* const sines = scratch.sines.data();
  double* const cosines = scratch.cosines.data();
  for (std::size_t i = from_slot; i < slots; ++i) {
    sines[i] = detail::vectorizable_sine(half[i]);
    cosines[i] = detail::vectorizable_sine(half[i] + 0.5 * std::numbers::pi);
  }
  for (std::size_t k = from_bone; k < dancer_rest_.size(); ++k) {
    // L_k = R_k E_k R_k^-1: the bone's rotation about its rest axes, in world
    // space, as the product of turns about the rest-rotated axes.
    // A product with the identity is skipped: it would return its other
    // factor exactly, and these products are most of the grounding's posing.
    const std::size_t first = first_slot_[k], end = first_slot_[k + 1];
    Quaternion turn{1.0, 0.0, 0.0, 0.0};
    for (std::size_t i = first; i < end; ++i) {
      const Vec3& u = slots_[i].world_axis;
      const Quaternion about{cosines[i], sines[i] * u[0], sines[i] * u[1], sines[i] * u[2]};
      turn = i == first ? about : rotation::multiply(about, turn);
    }
    Quaternion& world = scratch.dancer_world[k];
    if (dancer_parent_[k] < 0)
      world = turn;
    else if (first == end)
      world = scratch.dancer_world[static_cast<std::size_t>(dancer_parent_[k])];
    else
      world = rotation::multiply(scratch.dancer_world[static_cast<std::size_t>(dancer_parent_[k])],
                                 turn);
  }
}

void Retargeter::world_turns(std::span<const double> frame_degrees, std::span<Quaternion> out,
                             Scratch& scratch) const {
  if (frame_degrees.size() != kChannelCount || out.size() != targets_.size())
    throw std::invalid_argument("world_turns: one frame of 34 angles, one turn per bone");
  dancer_turns(frame_degrees.data(), scratch);
  target_turns(scratch, out);
}

void Retargeter::world_turns_from(std::span<const double> frame_degrees, std::size_t from_bone,
                                  std::span<const Quaternion> dancer_world,
                                  std::span<Quaternion> out, Scratch& scratch) const {
  if (frame_degrees.size() != kChannelCount || out.size() != targets_.size() ||
      from_bone > dancer_rest_.size() || dancer_world.size() != from_bone)
    throw std::invalid_argument(
        "world_turns_from: one frame of 34 angles, a turn per dancer bone before from_bone and "
        "per bone");
  scratch.dancer_world.assign(dancer_world.begin(), dancer_world.end());
  dancer_turns(frame_degrees.data(), scratch, from_bone);
  target_turns(scratch, out);
}

void Retargeter::target_turns(const Scratch& scratch, std::span<Quaternion> out) const {
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    const Target& target = targets_[t];
    const Quaternion& dancer = scratch.dancer_world[target.dancer_bone];
    out[t] = target.aligned ? rotation::multiply(dancer, target.alignment) : dancer;
  }
}

bool Retargeter::turns_dancer_like(const Retargeter& other) const noexcept {
  return dancer_parent_ == other.dancer_parent_ && slots_ == other.slots_ &&
         first_slot_ == other.first_slot_ && first_row_ == other.first_row_ && rows_ == other.rows_;
}

void Retargeter::retarget(std::span<const double> degrees, std::span<double> out) const {
  if (degrees.size() % kChannelCount != 0)
    throw std::invalid_argument("retarget: degrees must be frames x " +
                                std::to_string(kChannelCount));
  const std::size_t frames = degrees.size() / kChannelCount;
  const std::size_t bones = targets_.size();
  if (out.size() != frames * bones * 4)
    throw std::invalid_argument("retarget: out must be frames x bones x 4");
  Scratch scratch;
  for (std::size_t f = 0; f < frames; ++f) {
    dancer_turns(degrees.data() + f * kChannelCount, scratch);
    const std::vector<Quaternion>& world = scratch.dancer_world;  // D_k
    for (std::size_t t = 0; t < bones; ++t) {
      const Target& target = targets_[t];
      // Wanted world rotation of the target, relative to its parent chain's:
      // (A_a^-1 D_a^-1) D_k A_t, then expressed in the bone's rest frame.
      Quaternion relative = rotation::multiply(world[target.dancer_bone], target.alignment);
      if (target.ancestor >= 0) {
        const Target& above = targets_[static_cast<std::size_t>(target.ancestor)];
        const Quaternion ancestor = rotation::multiply(world[above.dancer_bone], above.alignment);
        relative = rotation::multiply(rotation::conjugate(ancestor), relative);
      }
      Quaternion q = rotation::multiply(
          rotation::multiply(rotation::conjugate(target.rest), relative), target.rest);
      double* slot = out.data() + (f * bones + t) * 4;
      const double* previous = f > 0 ? slot - bones * 4 : nullptr;
      const double same_side = previous ? q[0] * previous[0] + q[1] * previous[1] +
                                              q[2] * previous[2] + q[3] * previous[3]
                                        : q[0];
      if (same_side < 0.0)
        for (double& c : q) c = -c;
      std::copy(q.begin(), q.end(), slot);
    }
  }
}

std::size_t rotation_value_count(std::string_view mode) {
  if (mode == "QUATERNION" || mode == "AXIS_ANGLE") return 4;
  std::array<std::size_t, 3> axes{};
  if (rotation::parse_order(mode, axes)) return 3;
  throw std::invalid_argument("unknown rotation mode: " + std::string(mode));
}

namespace {

double nearest_turn(double angle, double previous) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  return angle + kTurn * std::round((previous - angle) / kTurn);
}

// The Euler angles nearest to `previous` among the two equivalent solutions,
// each wrapped by whole turns (what Blender's to_euler(order, compatible) does).
Vec3 compatible(Vec3 angles, const Vec3& previous, const std::array<std::size_t, 3>& order) {
  Vec3 other = angles;
  other[order[0]] += std::numbers::pi;
  other[order[1]] = std::numbers::pi - other[order[1]];
  other[order[2]] += std::numbers::pi;
  double best_distance = 0.0;
  Vec3 best{};
  for (int pick = 0; pick < 2; ++pick) {
    Vec3 candidate = pick == 0 ? angles : other;
    double distance = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      candidate[a] = nearest_turn(candidate[a], previous[a]);
      distance += std::abs(candidate[a] - previous[a]);
    }
    if (pick == 0 || distance < best_distance - 1e-12) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace

void quaternions_to_mode(std::span<const double> quaternions, std::string_view mode,
                         std::span<double> out) {
  const std::size_t width = rotation_value_count(mode);
  if (quaternions.size() % 4 != 0 || out.size() != quaternions.size() / 4 * width)
    throw std::invalid_argument("quaternions_to_mode: shapes must be frames x 4 and frames x n");
  const std::size_t frames = quaternions.size() / 4;
  std::array<std::size_t, 3> order{};
  const bool euler = rotation::parse_order(mode, order);
  Quaternion previous_q{1.0, 0.0, 0.0, 0.0};
  for (std::size_t f = 0; f < frames; ++f) {
    Quaternion q{quaternions[4 * f], quaternions[4 * f + 1], quaternions[4 * f + 2],
                 quaternions[4 * f + 3]};
    double* slot = out.data() + f * width;
    if (q[0] * previous_q[0] + q[1] * previous_q[1] + q[2] * previous_q[2] + q[3] * previous_q[3] <
        0.0)
      for (double& c : q) c = -c;
    if (mode == "QUATERNION") {
      std::copy(q.begin(), q.end(), slot);
    } else if (mode == "AXIS_ANGLE") {
      const double s = std::hypot(q[1], q[2], q[3]);
      slot[0] = 2.0 * std::atan2(s, q[0]);
      if (s < 1e-12) {  // no rotation: Blender's default axis, +Y
        slot[1] = 0.0, slot[2] = 1.0, slot[3] = 0.0;
      } else {
        slot[1] = q[1] / s, slot[2] = q[2] / s, slot[3] = q[3] / s;
      }
    } else if (euler) {
      Vec3 angles = rotation::euler_from_matrix(rotation::to_matrix(q), order);
      if (f > 0) angles = compatible(angles, {slot[-3], slot[-2], slot[-1]}, order);
      std::copy(angles.begin(), angles.end(), slot);
    }
    previous_q = q;
  }
}

}  // namespace dancevo::motion
