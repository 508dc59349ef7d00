// The "dancevo-bone-map" format: the presets parse, every kind of wrong input is
// rejected with an error that names the place, and a map survives a round trip.
#include <gtest/gtest.h>

#include <filesystem>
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

json dancer_document() { return json::parse(bone_map_preset_json("dancer")); }

// Parses `document` after `change` and returns the error's problem text.
std::string problem_after(const std::function<void(json&)>& change) {
  json document = dancer_document();
  change(document);
  try {
    parse_bone_map(document.dump(), "map.json", humanoid_34());
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("map.json"));
    return error.problem();
  }
  ADD_FAILURE() << "accepted: " << document.dump().substr(0, 200);
  return {};
}

TEST(BoneMapPresets, AllFourParseWithEveryChannelInOrder) {
  const auto names = bone_map_preset_names();
  ASSERT_EQ(names.size(), 4u);
  for (const auto name : names) {
    const BoneMap map =
        parse_bone_map(bone_map_preset_json(name), std::string(name), humanoid_34());
    EXPECT_EQ(map.name, name);
    ASSERT_EQ(map.channels.size(), kChannelCount);
    for (std::size_t c = 0; c < kChannelCount; ++c)
      EXPECT_EQ(map.channels[c].channel, humanoid_34().channels[c].name);
  }
}

TEST(BoneMapPresets, DancerIsTheIdentity) {
  const BoneMap map = parse_bone_map(bone_map_preset_json("dancer"), "dancer", humanoid_34());
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    const Channel& channel = humanoid_34().channels[c];
    EXPECT_EQ(map.channels[c].bone, channel.bone);
    EXPECT_EQ(map.channels[c].axis, euler_index(channel.axis));
    EXPECT_EQ(map.channels[c].sign, 1);
    EXPECT_EQ(map.channels[c].min_degrees, channel.min_degrees);
    EXPECT_EQ(map.channels[c].max_degrees, channel.max_degrees);
  }
  EXPECT_EQ(map.target_bones().size(), humanoid_34().bones.size());
}

TEST(BoneMapPresets, RigifySwitchesItsLimbsToFkAndKeepsTheTorsoRest) {
  const BoneMap map = parse_bone_map(bone_map_preset_json("rigify"), "rigify", humanoid_34());
  ASSERT_EQ(map.properties.size(), 6u);
  int ik_fk = 0;
  for (const auto& property : map.properties) {
    ik_fk += property.property == "IK_FK";
    EXPECT_EQ(property.value, 1.0);
  }
  EXPECT_EQ(ik_fk, 4);
  EXPECT_FALSE(map.aligns_to_dancer("torso"));
  EXPECT_TRUE(map.aligns_to_dancer("upper_arm_fk.L"));
}

TEST(BoneMapPresets, UnknownPresetNamesTheKnownOnes) {
  try {
    bone_map_preset_json("maya");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(error.problem().find("mixamo"), std::string::npos) << error.problem();
  }
}

TEST(BoneMapFormat, RoundTripThroughJsonIsExact) {
  for (const auto name : bone_map_preset_names()) {
    const BoneMap map = parse_bone_map(bone_map_preset_json(name), "a", humanoid_34());
    const BoneMap again = parse_bone_map(bone_map_to_json(map), "b", humanoid_34());
    EXPECT_EQ(bone_map_to_json(again), bone_map_to_json(map));
    EXPECT_EQ(again.keep_rest, map.keep_rest);
    EXPECT_EQ(again.properties.size(), map.properties.size());
  }
}

TEST(BoneMapFormat, RowsInAnyOrderComeBackInChannelOrder) {
  json document = dancer_document();
  std::reverse(document["channels"].begin(), document["channels"].end());
  const BoneMap map = parse_bone_map(document.dump(), "m", humanoid_34());
  EXPECT_EQ(map.channels.front().channel, "hips.pitch");
  EXPECT_EQ(map.channels.back().channel, "foot.R.pitch");
}

TEST(BoneMapFormat, NullBoneLeavesAChannelOut) {
  json document = dancer_document();
  document["channels"][8]["bone"] = nullptr;  // neck.pitch
  document["channels"][9]["bone"] = nullptr;  // neck.roll
  const BoneMap map = parse_bone_map(document.dump(), "m", humanoid_34());
  EXPECT_TRUE(map.channels[8].bone.empty());
  EXPECT_EQ(map.target_bones().size(), humanoid_34().bones.size() - 1);
}

TEST(BoneMapErrors, NotJsonOrNotAnObject) {
  EXPECT_THROW(parse_bone_map("{", "m", humanoid_34()), InputError);
  EXPECT_THROW(parse_bone_map("[1, 2]", "m", humanoid_34()), InputError);
}

// The map is read by the same JSON reader as dancer files: text that says two
// things, or holds a number beyond a double, is refused with its place.
TEST(BoneMapErrors, RepeatedKeysAndHugeNumbersAreRefused) {
  std::string text = dancer_document().dump();
  std::string repeated = text;
  repeated.insert(1, "\"name\":\"first\",");
  try {
    parse_bone_map(repeated, "map.json", humanoid_34());
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.problem(), "the key \"name\" appears twice in one object");
  }
  const auto limit = text.find("\"max_degrees\":") + std::string("\"max_degrees\":").size();
  text.replace(limit, text.find_first_of(",}", limit) - limit, "1e999");
  try {
    parse_bone_map(text, "map.json", humanoid_34());
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(
        error.problem().rfind("channels[0].max_degrees: the number 1e999 (line 1, column ", 0), 0u)
        << error.problem();
  }
}

TEST(BoneMapErrors, HeaderFields) {
  EXPECT_NE(problem_after([](json& d) { d["format"] = "dancevo-channel-map"; }).find("format"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["version"] = 3; }).find("version 3"), std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["version"] = "1"; }).find("integer"), std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d.erase("name"); }).find("\"name\""), std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["name"] = ""; }).find("empty"), std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["rest"] = "tpose"; }).find("rest"), std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["colour"] = 1; }).find("unknown field \"colour\""),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"] = 3; }).find("channels must be an array"),
            std::string::npos);
}

TEST(BoneMapErrors, RowFieldsNameTheRow) {
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["sign"] = 2;
            }).find("channels[4] (\"spine.roll\").sign must be 1 or -1, not 2"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"][4]["axis"] = "W"; }).find(".axis"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"][4]["bone"] = ""; }).find("null"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"][4]["bone"] = 7; }).find(".bone"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["min_degrees"] = "low";
            }).find("min_degrees must be a number"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["max_degrees"] = 200;
            }).find("outside [-180, 180]"),
            std::string::npos);
  EXPECT_NE(
      problem_after([](json& d) { d["channels"][4]["min_degrees"] = 15; }).find("min_degrees 15"),
      std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"][4].erase("sign"); }).find("\"sign\""),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["flip"] = true;
            }).find("unknown field \"flip\""),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["channels"][4] = 5; }).find("must be an object"),
            std::string::npos);
}

TEST(BoneMapErrors, ChannelsMustBeTheBodysEachOnce) {
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["channel"] = "tail.wag";
            }).find("\"tail.wag\" is not a channel"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][5]["channel"] = "spine.roll";
            }).find("listed twice"),
            std::string::npos);
  const std::string missing = problem_after([](json& d) {
    d["channels"].erase(d["channels"].begin() + 33);
    d["channels"].erase(d["channels"].begin() + 0);
  });
  EXPECT_NE(missing.find("\"hips.pitch\", \"foot.R.pitch\""), std::string::npos) << missing;
}

TEST(BoneMapErrors, TargetBonesFollowOneDancerBoneEachAxisOnce) {
  // chest.pitch onto the spine's target: two dancer bones on one target bone.
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][5]["bone"] = "spine";
            }).find("already takes the channels of \"spine\""),
            std::string::npos);
  // spine.roll turning about X as spine.pitch already does.
  EXPECT_NE(problem_after([](json& d) { d["channels"][4]["axis"] = "X"; }).find("about X"),
            std::string::npos);
  // one dancer bone split over two target bones.
  EXPECT_NE(problem_after([](json& d) {
              d["channels"][4]["bone"] = "lumbar";
            }).find("mapped onto two target bones"),
            std::string::npos);
}

TEST(BoneMapErrors, KeepRestAndProperties) {
  EXPECT_NE(problem_after([](json& d) {
              d["keep_rest"] = {"tail"};
            }).find("keep_rest[0]: \"tail\" is not a target bone"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["keep_rest"] = {"hips", "hips"};
            }).find("twice"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) { d["keep_rest"] = "hips"; }).find("array"),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["properties"] = json::array({{{"bone", "hips"}, {"property", "IK_FK"}}});
            }).find("properties[0]: missing field \"value\""),
            std::string::npos);
  EXPECT_NE(problem_after([](json& d) {
              d["properties"] = json::array({{{"bone", "hips"}, {"property", "a"}, {"value", 1}},
                                             {{"bone", "hips"}, {"property", "a"}, {"value", 2}}});
            }).find("set twice"),
            std::string::npos);
}

TEST(BoneMapFiles, MissingFileNamesThePath) {
  try {
    load_bone_map("/nonexistent/map.json", humanoid_34());
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("/nonexistent/map.json"));
  }
}

TEST(BoneMapFiles, SourcePresetsAreTheEmbeddedOnes) {
  for (const auto name : bone_map_preset_names()) {
    const auto path =
        std::filesystem::path(DANCEVO_MOTION_SOURCE) / "bone_maps" / (std::string(name) + ".json");
    EXPECT_EQ(bone_map_to_json(load_bone_map(path, humanoid_34())),
              bone_map_to_json(parse_bone_map(bone_map_preset_json(name), "x", humanoid_34())));
  }
}

}  // namespace
}  // namespace dancevo::motion
