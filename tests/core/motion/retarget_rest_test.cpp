// Rest-relative retargeting: identity on the dancer's own rig; a rig whose bones
// are rolled or point elsewhere moves its bones the same way in the world, also
// when a dancer bone between two mapped ones is left out. (Map rows, facing and
// bad rests: retarget_map_test.cpp; Euler conversion and simplification:
// retarget_keys_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "motion/retarget.hpp"
#include "retarget_rigs.hpp"

namespace dancevo::motion {
namespace {

using namespace retarget_rigs;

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

}  // namespace
}  // namespace dancevo::motion
