#pragma once
// What the retarget tests share: the dancer's body and its own bone map, random
// dances within the limits, target rigs made by turning every dancer rest, and
// both rigs posed in the world (as Blender poses them) to compare bone by bone.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include "motion/bone_map.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::motion::retarget_rigs {

using rotation::Vec3;

inline const ChannelMap& body() { return humanoid_34(); }

inline BoneMap dancer_map(RestAlignment rest = RestAlignment::dancer) {
  BoneMap map = parse_bone_map(bone_map_preset_json("dancer"), "dancer", body());
  map.rest = rest;
  return map;
}

inline Vec3 unit(Vec3 v) {
  const double n = std::hypot(v[0], v[1], v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Blender's rest frame of a dancer bone (align_roll toward z_axis).
inline Quaternion rest_of(const Bone& bone) {
  const Vec3 y =
      unit({bone.tail[0] - bone.head[0], bone.tail[1] - bone.head[1], bone.tail[2] - bone.head[2]});
  const double d = bone.z_axis[0] * y[0] + bone.z_axis[1] * y[1] + bone.z_axis[2] * y[2];
  const Vec3 z =
      unit({bone.z_axis[0] - d * y[0], bone.z_axis[1] - d * y[1], bone.z_axis[2] - d * y[2]});
  const Vec3 x{y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2], y[0] * z[1] - y[1] * z[0]};
  return rotation::from_matrix({x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]});
}

inline Quaternion random_rotation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  Quaternion q{normal(random), normal(random), normal(random), normal(random)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

inline std::vector<double> random_dance(std::size_t frames, std::mt19937& random,
                                        double overshoot = 1.0) {
  std::vector<double> degrees(frames * kChannelCount);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t c = 0; c < kChannelCount; ++c) {
      const Channel& ch = body().channels[c];
      std::uniform_real_distribution<double> angle(
          ch.middle_degrees() - overshoot * ch.half_range_degrees(),
          ch.middle_degrees() + overshoot * ch.half_range_degrees());
      degrees[f * kChannelCount + c] = angle(random);
    }
  return degrees;
}

// The world orientation of every dancer bone posed with one frame's angles.
inline std::vector<Quaternion> dancer_pose(const double* angles) {
  std::vector<Quaternion> world;
  for (std::size_t k = 0; k < body().bones.size(); ++k) {
    const Bone& bone = body().bones[k];
    std::array<double, 3> euler{};
    for (std::size_t c = 0; c < kChannelCount; ++c)
      if (body().channels[c].bone == bone.name)
        euler[euler_index(body().channels[c].axis)] = angles[c] * std::numbers::pi / 180.0;
    const Quaternion local = quaternion_from_euler(euler, body().rotation_mode);
    const Quaternion rest = rest_of(bone);
    // Blender: pose = parent_pose * parent_rest^-1 * rest * local.
    Quaternion parent_part = rest;
    if (!bone.parent.empty()) {
      const std::size_t p = *body().bone_index(bone.parent);
      parent_part = rotation::multiply(
          rotation::multiply(world[p], rotation::conjugate(rest_of(body().bones[p]))), rest);
    }
    world.push_back(rotation::multiply(parent_part, local));
  }
  return world;
}

struct Rig {
  std::vector<Quaternion> rests;
  std::vector<TargetRest> given;
};

// A target with the dancer's hierarchy and each bone's rest turned by `turn(k)`.
template <typename Turn>
inline Rig turned_rig(Turn turn) {
  Rig rig;
  for (std::size_t k = 0; k < body().bones.size(); ++k) {
    const Quaternion rest = rotation::multiply(turn(k), rest_of(body().bones[k]));
    rig.rests.push_back(rest);
    TargetRest given;
    given.rotation = rotation::to_matrix(rest);
    const auto& parent = body().bones[k].parent;
    given.ancestor = parent.empty() ? -1 : static_cast<int>(*body().bone_index(parent));
    rig.given.push_back(given);
  }
  return rig;
}

// Posed world orientations of the target rig's bones from retargeted locals.
inline std::vector<Quaternion> target_pose(const Rig& rig, const double* quaternions) {
  std::vector<Quaternion> world;
  for (std::size_t t = 0; t < rig.rests.size(); ++t) {
    const Quaternion local{quaternions[4 * t], quaternions[4 * t + 1], quaternions[4 * t + 2],
                           quaternions[4 * t + 3]};
    Quaternion parent_part = rig.rests[t];
    if (rig.given[t].ancestor >= 0) {
      const auto p = static_cast<std::size_t>(rig.given[t].ancestor);
      parent_part = rotation::multiply(
          rotation::multiply(world[p], rotation::conjugate(rig.rests[p])), rig.rests[t]);
    }
    world.push_back(rotation::multiply(parent_part, local));
  }
  return world;
}

inline double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(std::hypot(c[0], c[1], c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// The angle of the rotation from a to b (atan2, precise near zero where acos is not).
inline double rotation_angle(const Quaternion& a, const Quaternion& b) {
  const Quaternion d = rotation::multiply(rotation::conjugate(a), b);
  return 2.0 * std::atan2(std::hypot(d[1], d[2], d[3]), std::abs(d[0]));
}

}  // namespace dancevo::motion::retarget_rigs
