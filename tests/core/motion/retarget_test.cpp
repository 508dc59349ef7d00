// Rest-relative retargeting: identity on the dancer's own rig; a rig whose bones
// are rolled or point elsewhere moves its bones the same way in the world;
// limits, signs, bad rests. (Euler conversion and simplification:
// retarget_keys_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/errors.hpp"
#include "motion/bone_map.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::motion {
namespace {

using rotation::Mat3;
using rotation::Vec3;

const ChannelMap& body() { return humanoid_34(); }

BoneMap dancer_map(RestAlignment rest = RestAlignment::dancer) {
  BoneMap map = parse_bone_map(bone_map_preset_json("dancer"), "dancer", body());
  map.rest = rest;
  return map;
}

Vec3 unit(Vec3 v) {
  const double n = std::hypot(v[0], v[1], v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Blender's rest frame of a dancer bone (align_roll toward z_axis).
Quaternion rest_of(const Bone& bone) {
  const Vec3 y =
      unit({bone.tail[0] - bone.head[0], bone.tail[1] - bone.head[1], bone.tail[2] - bone.head[2]});
  const double d = bone.z_axis[0] * y[0] + bone.z_axis[1] * y[1] + bone.z_axis[2] * y[2];
  const Vec3 z =
      unit({bone.z_axis[0] - d * y[0], bone.z_axis[1] - d * y[1], bone.z_axis[2] - d * y[2]});
  const Vec3 x{y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2], y[0] * z[1] - y[1] * z[0]};
  return rotation::from_matrix({x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]});
}

Quaternion random_rotation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  Quaternion q{normal(random), normal(random), normal(random), normal(random)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

std::vector<double> random_dance(std::size_t frames, std::mt19937& random, double overshoot = 1.0) {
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
std::vector<Quaternion> dancer_pose(const double* angles) {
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
Rig turned_rig(Turn turn) {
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
std::vector<Quaternion> target_pose(const Rig& rig, const double* quaternions) {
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

double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(std::hypot(c[0], c[1], c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// The angle of the rotation from a to b (atan2, precise near zero where acos is not).
double rotation_angle(const Quaternion& a, const Quaternion& b) {
  const Quaternion d = rotation::multiply(rotation::conjugate(a), b);
  return 2.0 * std::atan2(std::hypot(d[1], d[2], d[3]), std::abs(d[0]));
}

TEST(RetargetDancer, OwnRigGetsItsOwnEulerAnglesBack) {
  std::mt19937 random(1);
  const Rig rig = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  const Retargeter retargeter(body(), dancer_map(), rig.given, "test");
  const std::size_t frames = 50;
  const auto degrees = random_dance(frames, random);
  std::vector<double> out(frames * retargeter.bone_count() * 4);
  retargeter.retarget(degrees, out);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t k = 0; k < body().bones.size(); ++k) {
      std::array<double, 3> euler{};
      for (std::size_t c = 0; c < kChannelCount; ++c)
        if (body().channels[c].bone == body().bones[k].name)
          euler[euler_index(body().channels[c].axis)] =
              degrees[f * kChannelCount + c] * std::numbers::pi / 180.0;
      const Quaternion want = quaternion_from_euler(euler, body().rotation_mode);
      const double* got = &out[(f * retargeter.bone_count() + k) * 4];
      EXPECT_LT(rotation_angle(want, {got[0], got[1], got[2], got[3]}), 1e-9);
    }
}

TEST(RetargetRest, RolledBonesKeepEveryWorldOrientation) {
  // Every target bone rolled about its own axis by a different angle: with the
  // target's own rest, the posed bones must point exactly where the dancer's do.
  std::mt19937 random(2);
  const Rig rig = turned_rig([](std::size_t k) {
    const Quaternion rest = rest_of(body().bones[k]);
    const Vec3 along = rotation::rotate(rest, {0, 1, 0});
    const double half = 0.37 * static_cast<double>(k + 1);
    return Quaternion{std::cos(half), std::sin(half) * along[0], std::sin(half) * along[1],
                      std::sin(half) * along[2]};
  });
  for (const auto rest : {RestAlignment::dancer, RestAlignment::target}) {
    const Retargeter retargeter(body(), dancer_map(rest), rig.given, "test");
    const auto degrees = random_dance(20, random);
    std::vector<double> out(20 * retargeter.bone_count() * 4);
    retargeter.retarget(degrees, out);
    for (std::size_t f = 0; f < 20; ++f) {
      const auto want = dancer_pose(&degrees[f * kChannelCount]);
      const auto got = target_pose(rig, &out[f * retargeter.bone_count() * 4]);
      for (std::size_t k = 0; k < want.size(); ++k) {
        // Same bone direction, and the same turn from rest in the world.
        EXPECT_LT(angle_between(rotation::rotate(want[k], {0, 1, 0}),
                                rotation::rotate(got[k], {0, 1, 0})),
                  1e-9);
        const Quaternion turn_d =
            rotation::multiply(want[k], rotation::conjugate(rest_of(body().bones[k])));
        const Quaternion turn_t = rotation::multiply(got[k], rotation::conjugate(rig.rests[k]));
        EXPECT_LT(rotation_angle(turn_d, turn_t), 1e-9) << body().bones[k].name;
      }
    }
  }
}

TEST(RetargetRest, BonesPointingElsewhereAreTurnedOntoTheDancersDirections) {
  // A T-pose-like rig: every bone's rest is an arbitrary rotation of the dancer's.
  std::mt19937 random(3);
  std::vector<Quaternion> turns;
  for (std::size_t k = 0; k < body().bones.size(); ++k) turns.push_back(random_rotation(random));
  const Rig rig = turned_rig([&turns](std::size_t k) { return turns[k]; });
  const Retargeter retargeter(body(), dancer_map(RestAlignment::dancer), rig.given, "test");
  const auto degrees = random_dance(30, random);
  std::vector<double> out(30 * retargeter.bone_count() * 4);
  retargeter.retarget(degrees, out);
  double worst = 0.0;
  for (std::size_t f = 0; f < 30; ++f) {
    const auto want = dancer_pose(&degrees[f * kChannelCount]);
    const auto got = target_pose(rig, &out[f * retargeter.bone_count() * 4]);
    for (std::size_t k = 0; k < want.size(); ++k)
      worst = std::max(worst, angle_between(rotation::rotate(want[k], {0, 1, 0}),
                                            rotation::rotate(got[k], {0, 1, 0})));
  }
  EXPECT_LT(worst, 1e-9);
  // With its own rest kept, the same rig turns by the dancer's world rotations instead.
  const Retargeter own(body(), dancer_map(RestAlignment::target), rig.given, "test");
  own.retarget(degrees, out);
  const auto want = dancer_pose(&degrees[0]);
  const auto got = target_pose(rig, &out[0]);
  for (std::size_t k = 0; k < want.size(); ++k) {
    const Quaternion turn_d =
        rotation::multiply(want[k], rotation::conjugate(rest_of(body().bones[k])));
    const Quaternion turn_t = rotation::multiply(got[k], rotation::conjugate(rig.rests[k]));
    EXPECT_LT(rotation_angle(turn_d, turn_t), 1e-9);
  }
}

TEST(RetargetRest, UnmappedDancerBoneStillCarriesItsChildrensDirection) {
  // No neck on the target: the head's ancestor is the chest, and the head still
  // points where the dancer's head points (the neck's turn is folded into it).
  BoneMap map = dancer_map();
  for (auto& row : map.channels)
    if (row.bone == "neck") row.bone.clear();
  Rig full = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  Rig rig;
  std::vector<std::size_t> dancer_index;
  for (std::size_t k = 0; k < body().bones.size(); ++k)
    if (body().bones[k].name != "neck") dancer_index.push_back(k);
  for (const std::size_t k : dancer_index) {
    rig.rests.push_back(full.rests[k]);
    TargetRest given = full.given[k];
    std::string parent = body().bones[k].parent;
    if (parent == "neck") parent = "chest";
    given.ancestor = -1;
    for (std::size_t i = 0; i < dancer_index.size(); ++i)
      if (body().bones[dancer_index[i]].name == parent) given.ancestor = static_cast<int>(i);
    rig.given.push_back(given);
  }
  const Retargeter retargeter(body(), map, rig.given, "test");
  ASSERT_EQ(retargeter.bone_count(), dancer_index.size());
  std::mt19937 random(4);
  const auto degrees = random_dance(5, random);
  std::vector<double> out(5 * retargeter.bone_count() * 4);
  retargeter.retarget(degrees, out);
  const auto want = dancer_pose(&degrees[4 * kChannelCount]);
  const auto got = target_pose(rig, &out[4 * retargeter.bone_count() * 4]);
  const std::size_t head = *body().bone_index("head");
  const auto at = static_cast<std::size_t>(
      std::find(dancer_index.begin(), dancer_index.end(), head) - dancer_index.begin());
  EXPECT_LT(
      angle_between(rotation::rotate(want[head], {0, 1, 0}), rotation::rotate(got[at], {0, 1, 0})),
      1e-9);
}

TEST(RetargetMap, LimitsClampAndSignsInvert) {
  const Rig rig = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  BoneMap map = dancer_map();
  const std::size_t elbow = *body().channel_index("forearm.L.pitch");
  map.channels[elbow].min_degrees = 0.0;
  map.channels[elbow].max_degrees = 30.0;
  const std::size_t spine = *body().channel_index("spine.pitch");
  map.channels[spine].sign = -1;
  const Retargeter retargeter(body(), map, rig.given, "test");
  std::vector<double> degrees(kChannelCount, 0.0);
  degrees[elbow] = 100.0;  // clamped to 30
  degrees[spine] = 20.0;   // becomes -20
  std::vector<double> out(retargeter.bone_count() * 4);
  retargeter.retarget(degrees, out);
  const auto q = [&out](std::size_t bone) {
    return Quaternion{out[4 * bone], out[4 * bone + 1], out[4 * bone + 2], out[4 * bone + 3]};
  };
  const double to_radians = std::numbers::pi / 180.0;
  EXPECT_LT(rotation_angle(q(*body().bone_index("forearm.L")),
                           rotation::axis_angle(0, 30.0 * to_radians)),
            1e-12);
  EXPECT_LT(
      rotation_angle(q(*body().bone_index("spine")), rotation::axis_angle(0, -20.0 * to_radians)),
      1e-12);
  // An axis remapped: spine.pitch about the bone's Z instead of X.
  map.channels[spine].axis = 2;
  map.channels[*body().channel_index("spine.roll")].bone.clear();
  const Retargeter swapped(body(), map, rig.given, "test");
  std::vector<double> out2(swapped.bone_count() * 4);
  swapped.retarget(degrees, out2);
  const std::size_t s = *body().bone_index("spine");
  EXPECT_LT(rotation_angle({out2[4 * s], out2[4 * s + 1], out2[4 * s + 2], out2[4 * s + 3]},
                           rotation::axis_angle(2, -20.0 * to_radians)),
            1e-12);
}

TEST(RetargetErrors, BadRestsNameTheBone) {
  Rig rig = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  for (const std::size_t i : {1, 4, 7}) rig.given[3].rotation[i] *= 2.0;  // Y scaled
  try {
    Retargeter(body(), dancer_map(), rig.given, "Armature");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("Armature"));
    EXPECT_NE(error.problem().find("\"neck\""), std::string::npos) << error.problem();
  }
  rig = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  rig.given[2].ancestor = 99;
  EXPECT_THROW(Retargeter(body(), dancer_map(), rig.given, "A"), InputError);
  rig.given[2].ancestor = 3;
  rig.given[3].ancestor = 2;  // a cycle
  EXPECT_THROW(Retargeter(body(), dancer_map(), rig.given, "A"), InputError);
  rig.given.pop_back();
  EXPECT_THROW(Retargeter(body(), dancer_map(), rig.given, "A"), InputError);
}

TEST(RetargetFacing, ACharacterTurnedAboutZDancesTurnedWithIt) {
  // The dancer's own rig turned as a whole about +Z: with its facing given, every
  // posed bone is the dancer's pose turned the same way; without it (0), the
  // bones point as the dancer's, i.e. the dance still faces -Y.
  std::mt19937 random(7);
  const auto degrees = random_dance(10, random);
  for (const double facing : {90.0, 180.0, -37.5}) {
    const Quaternion turn = rotation::axis_angle(2, facing * std::numbers::pi / 180.0);
    const Rig rig = turned_rig([&](std::size_t) { return turn; });
    const Retargeter turned(body(), dancer_map(), rig.given, "test", facing);
    const Retargeter unturned(body(), dancer_map(), rig.given, "test");
    std::vector<double> out(10 * turned.bone_count() * 4), plain(out.size());
    turned.retarget(degrees, out);
    unturned.retarget(degrees, plain);
    for (std::size_t f = 0; f < 10; ++f) {
      const auto want = dancer_pose(&degrees[f * kChannelCount]);
      const auto got = target_pose(rig, &out[f * turned.bone_count() * 4]);
      const auto as_before = target_pose(rig, &plain[f * turned.bone_count() * 4]);
      for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_LT(rotation_angle(rotation::multiply(turn, want[k]), got[k]), 1e-9)
            << facing << " " << body().bones[k].name;
        EXPECT_LT(angle_between(rotation::rotate(want[k], {0, 1, 0}),
                                rotation::rotate(as_before[k], {0, 1, 0})),
                  1e-9);
      }
    }
  }
  const Rig rig = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  EXPECT_THROW(Retargeter(body(), dancer_map(), rig.given, "A", std::nan("")), InputError);
}

}  // namespace
}  // namespace dancevo::motion
