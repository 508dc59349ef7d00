// Grounding on synthetic poses of the dancer's own rig and of rigs made from it:
// the support foot stays put, feet hand over without a jump, a crouch lowers
// the hips, a Y-up centimetre rig grounds like the metre one, the path turns
// with the facing and stays in its lane. Bad skeletons: grounder_errors_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "grounding/grounder.hpp"
#include "grounding_rigs.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {
namespace {

using namespace rigs;
namespace rotation = motion::rotation;

constexpr double kFps = 30.0;

Grounder dancer_grounder() {
  const RestSkeleton skeleton = dancer_skeleton(body());
  return Grounder(body(), dancer_map(), skeleton, dancer_mesh(skeleton), 0.0, "dancer");
}

// The indices of the mesh points on `bone`.
std::vector<std::size_t> points_on(const std::string& bone) {
  const RestSkeleton skeleton = dancer_skeleton(body());
  const auto mesh = dancer_mesh(skeleton);
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < mesh.size(); ++i)
    if (skeleton.bones[mesh[i].bone].name == bone) found.push_back(i);
  return found;
}

TEST(Grounding, OneLegLiftingLeavesTheOtherFootExactlyInPlace) {
  const Grounder grounder = dancer_grounder();
  // First a flat lift (knee twice the hip, the ankle keeping the sole level,
  // so no point of the lifting foot dips), then the knee comes up high.
  const auto degrees = dance(91, [](std::size_t f, const SetChannel& set) {
    const double lift = swing(std::min<std::size_t>(f, 45), 90.0);
    const double high = swing(f < 45 ? 0 : f - 45, 90.0);
    set("thigh.L.pitch", 20.0 * lift + 50.0 * high);
    set("shin.L.pitch", 40.0 * lift + 50.0 * high);
    set("foot.L.pitch", 20.0 * lift - 20.0 * high);
  });
  const RootPath path = grounder.ground(degrees, kFps);
  const auto world = grounded_points(grounder, degrees, path);
  const std::size_t n = grounder.body().point_count();
  const auto right = points_on("foot.R");
  double lowest_right = 1.0;
  for (const std::size_t i : right) lowest_right = std::min(lowest_right, world[3 * i + 2]);
  EXPECT_NEAR(lowest_right, 0.0, 1e-12);  // on the floor from the start
  for (std::size_t f = 0; f < path.frames; ++f) {
    EXPECT_EQ(path.support[f], 1) << "frame " << f;
    for (const std::size_t i : right)
      for (std::size_t d = 0; d < 3; ++d)
        ASSERT_NEAR(world[(f * n + i) * 3 + d], world[i * 3 + d], 1e-12) << "frame " << f;
  }
  // And the left foot really went up.
  const auto left = points_on("foot.L");
  double left_low = 1.0;
  for (const std::size_t i : left) left_low = std::min(left_low, world[(90 * n + i) * 3 + 2]);
  EXPECT_GT(left_low, 0.2);
}

TEST(Grounding, AlternatingLegsHandOverWithoutAJump) {
  // Steps in place, turning the hips: each planted foot is swung round the
  // hips, so the root must move to keep it where it landed.
  const Grounder grounder = dancer_grounder();
  const double step = 40.0;  // frames per step
  const auto degrees = dance(400, [&](std::size_t f, const SetChannel& set) {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(f) / (2.0 * step);
    const double left = std::max(0.0, std::sin(phase)), right = std::max(0.0, -std::sin(phase));
    set("thigh.L.pitch", 45.0 * left);
    set("shin.L.pitch", 70.0 * left);
    set("thigh.R.pitch", 45.0 * right);
    set("shin.R.pitch", 70.0 * right);
    set("hips.heading", 15.0 * std::sin(phase * 0.5));
  });
  const RootPath path = grounder.ground(degrees, kFps);
  std::size_t handovers = 0;
  for (std::size_t f = 1; f < path.frames; ++f)
    handovers += path.support[f] != path.support[f - 1] && path.support[f] != 2;
  EXPECT_GE(handovers, 8u);
  const FloorFigures figures = figures_of(grounder, degrees, path, kFps);
  EXPECT_LT(figures.largest_speed_change, 0.5);
  EXPECT_LE(figures.median_slide, 0.05);
  EXPECT_LE(figures.deepest, 0.01);
  EXPECT_GE(figures.on_floor, 0.9);
  // The planted legs carry the steps: the hips stay above their spot, and
  // the planted leg's angles are no longer the danced ones.
  double across = 0.0, changed = 0.0;
  for (std::size_t f = 0; f < path.frames; ++f) {
    across = std::max(across, std::hypot(path.translation[3 * f], path.translation[3 * f + 1]));
    changed = std::max(changed, std::abs(path.degrees[f * motion::kChannelCount + 24] -
                                         degrees[f * motion::kChannelCount + 24]));
  }
  EXPECT_EQ(across, 0.0);
  EXPECT_GT(changed, 5.0);
}

// A slow crouch over two seconds: both hips and knees bending to `hip` and
// `knee` degrees, the ankles to 20, the spine to `spine`.
std::vector<double> crouch(double hip, double knee, double spine) {
  return dance(61, [=](std::size_t f, const SetChannel& set) {
    const double bend = swing(f, 120.0);
    for (const char* side : {"L", "R"}) {
      set(std::string("thigh.") + side + ".pitch", hip * bend);
      set(std::string("shin.") + side + ".pitch", knee * bend);
      set(std::string("foot.") + side + ".pitch", 20.0 * bend);
    }
    set("spine.pitch", spine * bend);
  });
}

TEST(Grounding, ACrouchLowersTheHips) {
  const Grounder grounder = dancer_grounder();
  const auto degrees = crouch(60.0, 100.0, 25.0);
  const RootPath path = grounder.ground(degrees, kFps);
  // (Not all the way: with the feet flat the ankle stops at its 20 degrees.)
  EXPECT_LT(path.translation[3 * 60 + 2], path.translation[2] - 0.12);
  const FloorFigures figures = figures_of(grounder, degrees, path, kFps);
  EXPECT_EQ(figures.on_floor, 1.0);  // a slow crouch: the feet stay on the floor throughout
  EXPECT_LT(figures.highest, 0.005);
  EXPECT_LE(figures.deepest, 1e-9);
}

// The dancer's bones as a Mixamo FBX import stands: armature space Y-up in
// centimetres, the object turned +90 degrees about X and scaled 0.01, and
// every bone rolled its own way about itself.
RestSkeleton centimetre_rig() {
  RestSkeleton skeleton = dancer_skeleton(body());
  const motion::Quaternion up = rotation::axis_angle(0, std::numbers::pi / 2.0);
  for (std::size_t b = 0; b < skeleton.bones.size(); ++b) {
    RestBone& bone = skeleton.bones[b];
    // Into armature space and back out through the object: the world the add-on hands over.
    for (Vec3* point : {&bone.head, &bone.tail}) {
      Vec3 local = rotation::rotate(rotation::conjugate(up), *point);
      for (double& c : local) c *= 100.0;
      Vec3 world = rotation::rotate(up, local);
      for (double& c : world) c *= 0.01;
      *point = world;
    }
    const motion::Quaternion rest = rotation::from_matrix(bone.rotation);
    const motion::Quaternion roll = rotation::axis_angle(1, 0.37 * static_cast<double>(b + 1));
    bone.rotation = rotation::to_matrix(rotation::multiply(rest, roll));
  }
  skeleton.scale = 0.01;
  return skeleton;
}

std::vector<double> wild_dance(std::size_t frames) {
  return dance(frames, [](std::size_t f, const SetChannel& set) {
    const double t = static_cast<double>(f) / kFps;
    for (std::size_t c = 0; c < motion::kChannelCount; ++c) {
      const auto& channel = body().channels[c];
      set(channel.name, channel.middle_degrees() +
                            0.9 * channel.half_range_degrees() *
                                std::sin(t * (0.7 + 0.13 * static_cast<double>(c)) + 0.5 * c));
    }
  });
}

TEST(Grounding, ACentimetreYUpRiggedRigGroundsLikeTheMetreOne) {
  const RestSkeleton metres = dancer_skeleton(body());
  const RestSkeleton centimetres = centimetre_rig();
  const Grounder upright(body(), dancer_map(), metres, {}, std::nullopt, "metres");
  const Grounder imported(body(), dancer_map(), centimetres, {}, std::nullopt, "centimetres");
  const auto degrees = wild_dance(300);
  const RootPath a = upright.ground(degrees, kFps), b = imported.ground(degrees, kFps);
  ASSERT_EQ(a.frames, b.frames);
  double moved = 0.0;
  const motion::Quaternion rest_a = rotation::from_matrix(metres.bones[0].rotation);
  const motion::Quaternion rest_b = rotation::from_matrix(centimetres.bones[0].rotation);
  for (std::size_t f = 0; f < a.frames; ++f) {
    for (std::size_t d = 0; d < 3; ++d)
      EXPECT_NEAR(b.translation[3 * f + d], a.translation[3 * f + d], 1e-9) << "frame " << f;
    moved = std::max(moved, std::abs(a.translation[3 * f + 2] - a.translation[2]));
    // Keys: the same move, in the rolled root's axes, in centimetres.
    const Vec3 world =
        rotation::rotate(rest_a, {a.location[3 * f], a.location[3 * f + 1], a.location[3 * f + 2]});
    const Vec3 want = rotation::rotate(rotation::conjugate(rest_b), world);
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(b.location[3 * f + d], 100.0 * want[d], 1e-7);
  }
  EXPECT_GT(moved, 0.05);  // not a still dance that trivially agrees
}

TEST(Grounding, ARigWithLongerLegsLiftsItsSwingingFootInsteadOfRisingOverIt) {
  // The dancer's bones with shins 20 cm longer, grounded on their bone ends:
  // the right leg swings forward and back with the knee a little bent, which
  // clears the floor on the dancer's proportions but would go into it on this
  // rig's; the left leg stands straight. (A rig with one leg longer than the
  // other stands on the longer one where it is the lower: the planter's legs
  // are the rig's.)
  RestSkeleton longer = dancer_skeleton(body());
  for (RestBone& bone : longer.bones) {
    if (bone.name == "shin.R" || bone.name == "shin.L") bone.tail[2] -= 0.20;
    if (bone.name == "foot.R" || bone.name == "foot.L") bone.head[2] -= 0.20, bone.tail[2] -= 0.20;
  }
  const Grounder grounder(body(), dancer_map(), longer, {}, std::nullopt, "longer");
  const auto degrees = dance(120, [](std::size_t f, const SetChannel& set) {
    const double thigh = -10.0 + 40.0 * swing(f, 60.0);
    set("thigh.R.pitch", thigh);
    set("shin.R.pitch", 45.0);
    set("foot.R.pitch", 45.0 - thigh);  // the sole level
  });
  const RootPath path = grounder.ground(degrees, kFps);
  double low = INFINITY, high = -INFINITY;
  for (std::size_t f = 0; f < path.frames; ++f) {
    low = std::min(low, path.translation[3 * f + 2]);
    high = std::max(high, path.translation[3 * f + 2]);
  }
  EXPECT_LT(high - low, 0.01) << "the hips rose over the swinging foot";
  const FloorFigures figures = figures_of(grounder, degrees, path, kFps, 0.03);
  EXPECT_EQ(figures.on_floor, 1.0);  // the standing foot never leaves the floor
  EXPECT_LE(figures.deepest, 1e-9);
}

// A rig of other legs grounded on its bone ends under `degrees`, its feet on
// the floor throughout: the held feet, solved on the rig's own legs, stay to
// the micrometre (the rig's soles within its window of 3 cm).
void expect_feet_held(const RestSkeleton& rig, const std::vector<double>& degrees,
                      const char* name) {
  const Grounder grounder(body(), dancer_map(), rig, {}, std::nullopt, name);
  const RootPath path = grounder.ground(degrees, kFps);
  const FloorFigures figures = figures_of(grounder, degrees, path, kFps, 0.03);
  EXPECT_EQ(figures.on_floor, 1.0) << name;
  EXPECT_GT(figures.slide_samples, 100u) << name;
  EXPECT_LT(figures.median_slide, 1e-6) << name << ", m/s";
}

TEST(Grounding, ARigWithLongerShinsHoldsItsFeetOnItsOwnSoles) {
  // A crouch on a rig whose shins are 15 cm longer (feet set lower, its
  // floor their rest height): the same bending knees on longer shins would
  // carry the rig's feet across the floor if the legs were solved on the
  // dancer's lengths; solved on the rig's own, they stay.
  RestSkeleton longer = dancer_skeleton(body());
  for (RestBone& bone : longer.bones) {
    if (bone.name == "shin.L" || bone.name == "shin.R") bone.tail[2] -= 0.15;
    if (bone.name == "foot.L" || bone.name == "foot.R") bone.head[2] -= 0.15, bone.tail[2] -= 0.15;
  }
  // (12 mm/s when the planter's legs were the dancer's, held again on the
  // rig's soles; 62 without that.)
  expect_feet_held(longer, crouch(40.0, 70.0, 0.0), "longer shins");
}

TEST(Grounding, ARigWithShorterThighsAndWiderHipsHoldsItsFeetAsItSways) {
  // A rig whose thighs are 8 cm shorter and whose legs hang 4 cm further
  // out: a crouch with the hips swaying and turning, the feet on the floor
  // throughout. Its held feet, solved on its own legs, stay where they are.
  RestSkeleton other = dancer_skeleton(body());
  for (RestBone& bone : other.bones) {
    const bool left = bone.name.ends_with(".L"), right = bone.name.ends_with(".R");
    const bool leg = bone.name.starts_with("thigh") || bone.name.starts_with("shin") ||
                     bone.name.starts_with("foot");
    if (!leg || !(left || right)) continue;
    const double out = left ? 0.04 : -0.04;
    bone.head[0] += out, bone.tail[0] += out;
    if (!bone.name.starts_with("thigh")) bone.head[2] += 0.08;
    bone.tail[2] += 0.08;
  }
  const auto degrees = dance(90, [](std::size_t f, const SetChannel& set) {
    const double bend = swing(f, 90.0);
    for (const char* side : {"L", "R"}) {
      set(std::string("thigh.") + side + ".pitch", 40.0 * bend);
      set(std::string("shin.") + side + ".pitch", 70.0 * bend);
    }
    set("hips.roll", 8.0 * std::sin(static_cast<double>(f) / 9.0));
    set("hips.heading", 10.0 * std::sin(static_cast<double>(f) / 13.0));
  });
  expect_feet_held(other, degrees, "other legs");  // 2.8 mm/s on the dancer's legs
}

TEST(Grounding, ThePathTurnsWithTheFacing) {
  // The same rig turned to face +X (every rest and place turned 90 degrees
  // about +Z), given that facing: the root path turns with it.
  RestSkeleton turned = dancer_skeleton(body());
  const motion::Quaternion quarter = rotation::axis_angle(2, std::numbers::pi / 2.0);
  for (RestBone& bone : turned.bones) {
    bone.head = rotation::rotate(quarter, bone.head);
    bone.tail = rotation::rotate(quarter, bone.tail);
    bone.rotation =
        rotation::to_matrix(rotation::multiply(quarter, rotation::from_matrix(bone.rotation)));
  }
  const Grounder front(body(), dancer_map(), dancer_skeleton(body()), {}, std::nullopt, "front");
  const Grounder side(body(), dancer_map(), turned, {}, std::nullopt, "side", 90.0);
  const auto degrees = wild_dance(200);
  const RootPath a = front.ground(degrees, kFps), b = side.ground(degrees, kFps);
  for (std::size_t f = 0; f < a.frames; ++f) {
    const Vec3 want = rotation::rotate(
        quarter, {a.translation[3 * f], a.translation[3 * f + 1], a.translation[3 * f + 2]});
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(b.translation[3 * f + d], want[d], 1e-9);
  }
}

TEST(Grounding, ARootBelowATurningBoneGetsKeysInItsParentsTurn) {
  // The hips channels turn a "master" bone; the root-motion bone is an
  // unmapped "pelvis" below it carrying the legs, so its location axes turn
  // with the master: Blender moves it by W_master R_pelvis location.
  RestSkeleton skeleton = dancer_skeleton(body());
  RestBone pelvis = skeleton.bones[0];
  pelvis.name = "pelvis";
  pelvis.parent = 0;
  skeleton.bones.push_back(pelvis);
  const int pelvis_index = static_cast<int>(skeleton.bones.size() - 1);
  for (RestBone& bone : skeleton.bones)
    if (bone.name == "thigh.L" || bone.name == "thigh.R" || bone.name == "spine")
      bone.parent = pelvis_index;
  skeleton.bones[0].name = "master";
  motion::BoneMap map = dancer_map();
  for (auto& row : map.channels)
    if (row.bone == "hips") row.bone = "master";
  map.root_motion.bone = "pelvis";
  const Grounder grounder(body(), map, skeleton, {}, std::nullopt, "master");
  const auto degrees = wild_dance(120);
  const RootPath path = grounder.ground(degrees, kFps);
  const motion::Quaternion rest = rotation::from_matrix(pelvis.rotation);
  Body::Pose pose;
  for (std::size_t f = 0; f < path.frames; ++f) {
    grounder.body().pose(degrees.data() + f * motion::kChannelCount, pose);
    const auto master = pose.turns[0];  // the map's first target bone
    const Vec3 moved = rotation::rotate(
        master, rotation::rotate(rest, {path.location[3 * f], path.location[3 * f + 1],
                                        path.location[3 * f + 2]}));
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(moved[d], path.translation[3 * f + d], 1e-12);
  }
}

TEST(Grounding, DancersStayInTheirLanes) {
  // A minute of feet stepping while the hips turn one way more than the
  // other: planted feet would walk the dancer off; the pull brings it back.
  const Grounder grounder = dancer_grounder();
  const auto degrees = dance(1800, [](std::size_t f, const SetChannel& set) {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(f) / 36.0;
    set("thigh.L.pitch", 40.0 * std::max(0.0, std::sin(phase)));
    set("thigh.R.pitch", 40.0 * std::max(0.0, -std::sin(phase)));
    set("shin.L.pitch", 60.0 * std::max(0.0, std::sin(phase)));
    set("shin.R.pitch", 60.0 * std::max(0.0, -std::sin(phase)));
    set("hips.heading",
        20.0 * std::sin(phase * 0.5 + 0.4) * (std::sin(phase * 0.5) > 0 ? 1.0 : 0.3));
  });
  const RootPath path = grounder.ground(degrees, kFps);
  double farthest = 0.0;
  for (std::size_t f = 0; f < path.frames; ++f)
    farthest = std::max(farthest, std::hypot(path.translation[3 * f], path.translation[3 * f + 1]));
  EXPECT_LT(farthest, 0.5);
}

// A grounder keeps its buffers between groundings (ReusePool): what one
// grounding leaves in them must not reach the next.
TEST(Grounding, AGrounderGroundsEachDanceAsAFreshOneWould) {
  const Grounder used = dancer_grounder();
  auto longer = wild_dance(240);
  for (double& angle : longer) angle *= 0.6;
  const auto degrees = wild_dance(150);
  const RootPath before = used.ground(degrees, kFps);
  (void)used.ground(longer, kFps);  // longer: its buffers outgrow the next dance's
  const RootPath again = used.ground(degrees, kFps);
  const RootPath fresh = dancer_grounder().ground(degrees, kFps);
  for (const RootPath* path : {&before, &again}) {
    ASSERT_EQ(path->frames, fresh.frames);
    EXPECT_EQ(path->degrees, fresh.degrees);
    EXPECT_EQ(path->location, fresh.location);
    EXPECT_EQ(path->translation, fresh.translation);
    EXPECT_EQ(path->support, fresh.support);
  }
  std::vector<double> planted(degrees.size()), location(150 * 3);
  used.ground_into(degrees, kFps, planted, location);
  EXPECT_EQ(planted, fresh.degrees);
  EXPECT_EQ(location, fresh.location);
}

TEST(Grounding, SeveralDancesAtOnceAreEachAsAlone) {
  const Grounder grounder = dancer_grounder();
  std::vector<std::vector<double>> dances;
  for (std::size_t d = 0; d < 5; ++d) {
    auto degrees = wild_dance(90);
    for (double& angle : degrees) angle *= 0.5 + 0.1 * static_cast<double>(d);
    dances.push_back(std::move(degrees));
  }
  std::vector<std::span<const double>> spans(dances.begin(), dances.end());
  std::vector<double> locations(5 * 90 * 3), planted(5 * 90 * 34);
  ground_all_into(grounder, spans, kFps, planted, locations);
  for (std::size_t d = 0; d < 5; ++d) {
    const RootPath alone = grounder.ground(dances[d], kFps);
    for (std::size_t i = 0; i < alone.location.size(); ++i)
      ASSERT_EQ(locations[d * 270 + i], alone.location[i]);
    for (std::size_t i = 0; i < alone.degrees.size(); ++i)
      ASSERT_EQ(planted[d * 90 * 34 + i], alone.degrees[i]);
  }
}

}  // namespace
}  // namespace dancevo::grounding
