// What the grounding refuses, each with an error that says what to fix: maps
// naming no feet or no root, skeletons with a cycle or missing bones, soles
// that do not follow their leg, bad dances and parameters.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "grounding/grounder.hpp"
#include "grounding_rigs.hpp"

namespace dancevo::grounding {
namespace {

using namespace rigs;

template <typename Make>
std::string problem_of(Make make) {
  try {
    make();
  } catch (const InputError& error) {
    return error.problem();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

#define EXPECT_MENTIONS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "the problem was: " << (text)

Grounder grounder_with(const motion::BoneMap& map, const RestSkeleton& skeleton) {
  return Grounder(body(), map, skeleton, {}, std::nullopt, "rig.blend");
}

TEST(GroundingErrors, NoFootBonesNamed) {
  motion::BoneMap map = dancer_map();
  map.root_motion.left_foot.clear();
  const auto problem = problem_of([&] { grounder_with(map, dancer_skeleton(body())); });
  EXPECT_MENTIONS(problem, "no left foot bones");
  EXPECT_MENTIONS(problem, "root_motion.left_foot");
  // A version 1 map whose foot channels are left out has no soles by default.
  nlohmann::json document = nlohmann::json::parse(motion::bone_map_preset_json("dancer"));
  document["version"] = 1;
  document.erase("root_motion");
  for (auto& row : document["channels"])
    if (row["bone"] == "foot.L") row["bone"] = nullptr;
  const motion::BoneMap version1 = motion::parse_bone_map(document.dump(), "v1.json", body());
  EXPECT_MENTIONS(problem_of([&] { grounder_with(version1, dancer_skeleton(body())); }),
                  "no left foot bones");
}

TEST(GroundingErrors, NoRootBone) {
  motion::BoneMap map = dancer_map();
  map.root_motion.bone.clear();
  EXPECT_MENTIONS(problem_of([&] { grounder_with(map, dancer_skeleton(body())); }),
                  "no root-motion bone");
}

TEST(GroundingErrors, ACycleInTheSkeleton) {
  RestSkeleton skeleton = dancer_skeleton(body());
  skeleton.bones[0].parent = 2;  // hips under chest, which is under spine, under hips
  EXPECT_MENTIONS(problem_of([&] { grounder_with(dancer_map(), skeleton); }), "cycle");
}

TEST(GroundingErrors, BonesTheMapNamesAreMissing) {
  RestSkeleton skeleton = dancer_skeleton(body());
  skeleton.bones.pop_back();  // foot.R
  const auto problem = problem_of([&] { grounder_with(dancer_map(), skeleton); });
  EXPECT_MENTIONS(problem, "\"foot.R\"");
  EXPECT_EQ(problem_of([&] {
              motion::BoneMap map = dancer_map();
              map.root_motion.right_foot = {{"toe.R", ""}};
              grounder_with(map, dancer_skeleton(body()));
            }).find("sole bone \"toe.R\" is not in the skeleton") != std::string::npos,
            true);
}

TEST(GroundingErrors, SolesMustFollowTheirLegAndHangBelowTheRoot) {
  motion::BoneMap map = dancer_map();
  map.root_motion.left_foot = {{"hand.L", ""}};
  auto problem = problem_of([&] { grounder_with(map, dancer_skeleton(body())); });
  EXPECT_MENTIONS(problem, "does not follow the left leg");
  EXPECT_MENTIONS(problem, "dances the dancer's hand.L");
  map = dancer_map();
  map.root_motion.bone = "spine";  // the legs hang from the hips, above the spine
  problem = problem_of([&] { grounder_with(map, dancer_skeleton(body())); });
  EXPECT_MENTIONS(problem, "not below the root-motion bone \"spine\"");
  map = dancer_map();
  map.root_motion.right_foot = {{"foot.R", "chest"}};
  EXPECT_MENTIONS(problem_of([&] { grounder_with(map, dancer_skeleton(body())); }),
                  "does not follow the right leg");
}

TEST(GroundingErrors, ScaleAndPoints) {
  RestSkeleton skeleton = dancer_skeleton(body());
  skeleton.scale = -1.0;
  EXPECT_MENTIONS(problem_of([&] { grounder_with(dancer_map(), skeleton); }), "scale");
  skeleton.scale = 1.0;
  EXPECT_MENTIONS(problem_of([&] {
                    Grounder(body(), dancer_map(), skeleton, {{99, {0, 0, 0}}}, 0.0, "mesh");
                  }),
                  "point 0 is on bone 99");
  // A mesh with no vertex on a foot has no sole there.
  std::vector<BodyPoint> no_feet;
  for (const BodyPoint& point : dancer_mesh(skeleton))
    if (skeleton.bones[point.bone].name != "foot.L") no_feet.push_back(point);
  EXPECT_MENTIONS(
      problem_of([&] { Grounder(body(), dancer_map(), skeleton, no_feet, 0.0, "mesh"); }),
      "no point of the body is on the left sole bones");
}

TEST(GroundingErrors, BadDancesAndParameters) {
  const Grounder grounder(body(), dancer_map(), dancer_skeleton(body()), {}, std::nullopt, "rig");
  std::vector<double> degrees(34 * 3, 0.0);
  EXPECT_MENTIONS(problem_of([&] { grounder.ground(degrees, 0.0); }), "fps");
  degrees.push_back(1.0);
  EXPECT_MENTIONS(problem_of([&] { grounder.ground(degrees, 30.0); }), "whole frames");
  degrees.pop_back();
  degrees[40] = std::nan("");
  EXPECT_MENTIONS(problem_of([&] { grounder.ground(degrees, 30.0); }), "frame 1, channel 6");
  GroundingParameters parameters;
  parameters.contact_band = 0.0;
  EXPECT_MENTIONS(problem_of([&] {
                    Grounder(body(), dancer_map(), dancer_skeleton(body()), {}, std::nullopt, "rig",
                             0.0, parameters);
                  }),
                  "contact_band");
  parameters = {};
  parameters.flip_degrees = parameters.flip_return_degrees;  // a flip that is its own return
  EXPECT_MENTIONS(problem_of([&] {
                    Grounder(body(), dancer_map(), dancer_skeleton(body()), {}, std::nullopt, "rig",
                             0.0, parameters);
                  }),
                  "flip_degrees");
}

}  // namespace
}  // namespace dancevo::grounding
