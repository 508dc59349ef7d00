// Version 2 of the bone-map format: "root_motion" names the bone that carries
// the dance's translation and the sole bones of each foot; version 1 files
// still load, with the documented default (BONE_MAPS.md, "Root motion").
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "motion/bone_map.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::motion {
namespace {

using nlohmann::json;

json mixamo_document() { return json::parse(bone_map_preset_json("mixamo")); }

std::string problem_after(const std::function<void(json&)>& change) {
  json document = mixamo_document();
  change(document);
  try {
    parse_bone_map(document.dump(), "map.json", humanoid_34());
  } catch (const InputError& error) {
    return error.problem();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

#define EXPECT_MENTIONS(text, part) \
  EXPECT_NE((text).find(part), std::string::npos) << "the problem was: " << (text)

TEST(BoneMapRoot, PresetsNameTheirRootAndSoles) {
  const auto map_of = [](std::string_view name) {
    return parse_bone_map(bone_map_preset_json(name), name, humanoid_34());
  };
  EXPECT_EQ(map_of("dancer").root_motion.bone, "hips");
  EXPECT_EQ(map_of("rigify-metarig").root_motion.bone, "spine");
  EXPECT_EQ(map_of("rigify").root_motion.bone, "torso");
  EXPECT_EQ(map_of("mixamo").root_motion.bone, "mixamorig:Hips");
  const RootMotionBones rigify = map_of("rigify").root_motion;
  ASSERT_EQ(rigify.left_foot.size(), 3u);
  EXPECT_EQ(rigify.left_foot[2], (SoleBone{"ORG-heel.02.L", "foot_fk.L"}));
  EXPECT_EQ(rigify.right_foot[0], (SoleBone{"foot_fk.R", ""}));
  const RootMotionBones metarig = map_of("rigify-metarig").root_motion;
  ASSERT_EQ(metarig.right_foot.size(), 3u);
  EXPECT_EQ(metarig.right_foot[2].bone, "heel.02.R");
}

TEST(BoneMapRoot, VersionOneLoadsWithTheDefault) {
  json document = mixamo_document();
  document["version"] = 1;
  document.erase("root_motion");
  const BoneMap map = parse_bone_map(document.dump(), "old.json", humanoid_34());
  EXPECT_EQ(map.root_motion.bone, "mixamorig:Hips");  // the hips channels' bone
  EXPECT_EQ(map.root_motion.left_foot, (std::vector<SoleBone>{{"mixamorig:LeftFoot", ""}}));
  EXPECT_EQ(map.root_motion.right_foot, (std::vector<SoleBone>{{"mixamorig:RightFoot", ""}}));
  // Written back, it is a version 2 file with the default spelled out.
  const json written = json::parse(bone_map_to_json(map));
  EXPECT_EQ(written["version"], 2);
  EXPECT_EQ(written["root_motion"]["bone"], "mixamorig:Hips");
  // Without a bone for the hips or a foot, the default has none either.
  for (auto& row : document["channels"])
    if (row["bone"] == "mixamorig:Hips" || row["bone"] == "mixamorig:LeftFoot")
      row["bone"] = nullptr;
  const BoneMap partial = parse_bone_map(document.dump(), "old.json", humanoid_34());
  EXPECT_TRUE(partial.root_motion.bone.empty());
  EXPECT_TRUE(partial.root_motion.left_foot.empty());
  EXPECT_EQ(partial.root_motion.right_foot.size(), 1u);
  EXPECT_EQ(json::parse(bone_map_to_json(partial)).count("root_motion"), 0u);
  // A version 2 file without root_motion gets the same default.
  document["version"] = 2;
  EXPECT_TRUE(parse_bone_map(document.dump(), "new.json", humanoid_34()).root_motion.bone.empty());
}

TEST(BoneMapRoot, RoundTripKeepsEveryEntry) {
  for (const auto name : bone_map_preset_names()) {
    const BoneMap map = parse_bone_map(bone_map_preset_json(name), name, humanoid_34());
    const BoneMap again = parse_bone_map(bone_map_to_json(map), name, humanoid_34());
    EXPECT_EQ(again.root_motion, map.root_motion) << name;
  }
}

TEST(BoneMapRoot, WrongRootMotionIsRefusedWithItsPlace) {
  EXPECT_MENTIONS(problem_after([](json& d) {
                    d["version"] = 1;  // version 1 has no root_motion
                  }),
                  "unknown field \"root_motion\"");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"] = "Hips"; }),
                  "root_motion must be an object");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"]["bone"] = ""; }),
                  "root_motion.bone must not be empty");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"].erase("right_foot"); }),
                  "missing field \"right_foot\"");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"]["left_foot"] = json::array(); }),
                  "root_motion.left_foot must be a non-empty array");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"]["left_foot"][1] = 3; }),
                  "root_motion.left_foot[1] must be a bone name");
  EXPECT_MENTIONS(
      problem_after([](json& d) { d["root_motion"]["right_foot"][0] = "mixamorig:LeftFoot"; }),
      "\"mixamorig:LeftFoot\" is listed twice");
  EXPECT_MENTIONS(problem_after([](json& d) {
                    d["root_motion"]["left_foot"][0] = {{"bone", "a"}, {"follow", "b"}};
                  }),
                  "root_motion.left_foot[0]: unknown field \"follow\"");
  EXPECT_MENTIONS(problem_after([](json& d) {
                    d["root_motion"]["left_foot"][0] = {{"bone", "a"}};
                  }),
                  "missing field \"follows\"");
  EXPECT_MENTIONS(
      problem_after([](json& d) { d["root_motion"]["bone"] = "mixamorig:LeftToeBase"; }),
      "is the root-motion bone and a sole bone");
  EXPECT_MENTIONS(problem_after([](json& d) { d["root_motion"]["feet"] = 1; }),
                  "root_motion: unknown field \"feet\"");
}

}  // namespace
}  // namespace dancevo::motion
