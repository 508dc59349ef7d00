// Retargeting through the bone map's rows (limits, signs, remapped axes), the
// target's facing, and rests that must be refused. (The rest-relative math:
// retarget_rest_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/errors.hpp"
#include "motion/retarget.hpp"
#include "retarget_rigs.hpp"

namespace dancevo::motion {
namespace {

using namespace retarget_rigs;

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
