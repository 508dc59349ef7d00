// The built-in body and the checks that keep bad channel maps out.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::motion {
namespace {

using nlohmann::json;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

const std::filesystem::path kSourceJson =
    std::filesystem::path(DANCEVO_MOTION_SOURCE) / "channel_maps" / "humanoid-34.json";

TEST(MotionChannelMap, EmbeddedTextIsTheSourceFile) {
  const std::string on_disk = read_text(kSourceJson);
  ASSERT_FALSE(on_disk.empty()) << kSourceJson;
  EXPECT_EQ(humanoid_34_json(), on_disk);
}

TEST(MotionChannelMap, EmbeddedMapHas34ChannelsWithOrderedLimitsAroundRest) {
  const ChannelMap& map = humanoid_34();
  EXPECT_EQ(map.name, "humanoid-34");
  EXPECT_EQ(map.name, kDefaultChannelMapName);
  EXPECT_EQ(map.version, 1);
  EXPECT_EQ(map.rotation_mode, "YXZ");
  ASSERT_EQ(map.channels.size(), 34u);
  std::set<std::string> names;
  for (const Channel& channel : map.channels) {
    EXPECT_LT(channel.min_degrees, channel.max_degrees) << channel.name;
    // The rest pose (every angle 0) must be reachable, so the first frame is it.
    EXPECT_LE(channel.min_degrees, 0.0) << channel.name;
    EXPECT_GE(channel.max_degrees, 0.0) << channel.name;
    EXPECT_EQ(channel.name, channel.bone + "." + std::string(axis_name(channel.axis)));
    EXPECT_TRUE(map.bone_index(channel.bone).has_value()) << channel.name;
    EXPECT_FALSE(channel.positive.empty()) << channel.name;
    names.insert(channel.name);
  }
  EXPECT_EQ(names.size(), 34u);
}

TEST(MotionChannelMap, EmbeddedMapCoversEveryBodyPart) {
  const ChannelMap& map = humanoid_34();
  const std::set<std::string> parts = {
      "head",        "neck",      "spine",     "chest",  "hips",   "upper_arm.L",
      "upper_arm.R", "forearm.L", "forearm.R", "hand.L", "hand.R", "thigh.L",
      "thigh.R",     "shin.L",    "shin.R",    "foot.L", "foot.R"};
  std::set<std::string> driven;
  for (const Channel& channel : map.channels) driven.insert(channel.bone);
  EXPECT_EQ(driven, parts);
  std::set<std::string> bones;
  for (const Bone& bone : map.bones) bones.insert(bone.name);
  EXPECT_EQ(bones, parts);
}

TEST(MotionChannelMap, AxesFollowBlenderBoneConvention) {
  EXPECT_EQ(euler_letter(Axis::pitch), 'X');
  EXPECT_EQ(euler_letter(Axis::heading), 'Y');
  EXPECT_EQ(euler_letter(Axis::roll), 'Z');
  EXPECT_EQ(euler_index(Axis::heading), 1u);
  EXPECT_EQ(axis_from_name("roll"), Axis::roll);
  EXPECT_FALSE(axis_from_name("yaw").has_value());
  // The file spells the same convention out.
  const json document = json::parse(humanoid_34_json());
  for (const json& channel : document["channels"]) {
    const auto axis = axis_from_name(channel["axis"].get<std::string>());
    ASSERT_TRUE(axis.has_value());
    EXPECT_EQ(channel["euler"].get<std::string>(), std::string(1, euler_letter(*axis)));
  }
}

TEST(MotionChannelMap, LeftAndRightSidesMirrorEachOther) {
  // Mirroring across the body flips the sense of twist (Y) and roll (Z) but not
  // of pitch (X), so the right side's limits are the left's, negated and swapped.
  const ChannelMap& map = humanoid_34();
  int pairs = 0;
  for (const Channel& left : map.channels) {
    const auto at = left.name.find(".L.");
    if (at == std::string::npos) continue;
    std::string right_name = left.name;
    right_name.replace(at, 3, ".R.");
    const auto right_index = map.channel_index(right_name);
    ASSERT_TRUE(right_index.has_value()) << right_name;
    const Channel& right = map.channels[*right_index];
    if (left.axis == Axis::pitch) {
      EXPECT_EQ(right.min_degrees, left.min_degrees) << right.name;
      EXPECT_EQ(right.max_degrees, left.max_degrees) << right.name;
    } else {
      EXPECT_EQ(right.min_degrees, -left.max_degrees) << right.name;
      EXPECT_EQ(right.max_degrees, -left.min_degrees) << right.name;
    }
    ++pairs;
  }
  EXPECT_EQ(pairs, 11);
}

TEST(MotionChannelMap, BonesComeParentFirstFromOneRoot) {
  const ChannelMap& map = humanoid_34();
  ASSERT_FALSE(map.bones.empty());
  EXPECT_TRUE(map.bones.front().parent.empty());
  for (std::size_t i = 1; i < map.bones.size(); ++i) {
    const auto parent = map.bone_index(map.bones[i].parent);
    ASSERT_TRUE(parent.has_value()) << map.bones[i].name;
    EXPECT_LT(*parent, i) << map.bones[i].name;
  }
}

TEST(MotionChannelMap, LoadsAMapFromAFile) {
  json document = json::parse(humanoid_34_json());
  document["name"] = "my-humanoid";
  document["channels"][0]["max_degrees"] = 12.5;
  const auto path = std::filesystem::temp_directory_path() / "dancevo_motion_good_map.json";
  std::ofstream(path) << document.dump(2);
  const ChannelMap map = load_channel_map(path);
  std::filesystem::remove(path);
  EXPECT_EQ(map.name, "my-humanoid");
  EXPECT_EQ(map.channels[0].max_degrees, 12.5);
  EXPECT_EQ(map.channels.size(), 34u);
}

// A bad map: what is changed in the built-in document, and the words the error
// must contain.
struct BadMap {
  const char* what;
  std::function<void(json&)> spoil;
  std::string expected_problem;
};

// gtest prints a parameter with this instead of its bytes.
void PrintTo(const BadMap& bad, std::ostream* out) { *out << bad.what; }

class MotionChannelMapRejects : public testing::TestWithParam<BadMap> {};

TEST_P(MotionChannelMapRejects, WithAClearMessageNamingTheFile) {
  json document = json::parse(humanoid_34_json());
  GetParam().spoil(document);
  const std::filesystem::path source = "maps/bad.json";
  try {
    parse_channel_map(document.dump(), source);
    FAIL() << "accepted a map with " << GetParam().what;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), source);
    EXPECT_NE(error.problem().find(GetParam().expected_problem), std::string::npos)
        << "problem was: " << error.problem();
    EXPECT_EQ(std::string(error.what()).rfind("maps/bad.json: ", 0), 0u) << error.what();
  }
}

json& channel(json& document, std::size_t index) { return document["channels"][index]; }

INSTANTIATE_TEST_SUITE_P(
    BadMaps, MotionChannelMapRejects,
    testing::Values(
        BadMap{"33 channels", [](json& d) { d["channels"].erase(0); },
               "has 33 channels, expected 34"},
        BadMap{"35 channels", [](json& d) { d["channels"].push_back(d["channels"][0]); },
               "has 35 channels, expected 34"},
        BadMap{"min == max",
               [](json& d) {
                 channel(d, 3)["min_degrees"] = 30;
                 channel(d, 3)["max_degrees"] = 30;
               },
               "channels[3]: channel \"spine.pitch\" has min_degrees 30 >= max_degrees 30"},
        BadMap{"min > max", [](json& d) { channel(d, 5)["min_degrees"] = 90; }, ">= max_degrees"},
        BadMap{"an unknown axis", [](json& d) { channel(d, 2)["axis"] = "yaw"; },
               "channels[2]: unknown axis \"yaw\""},
        BadMap{"a wrong Euler letter", [](json& d) { channel(d, 0)["euler"] = "Z"; },
               "axis pitch is Euler X, not \"Z\""},
        BadMap{"a duplicate channel name",
               [](json& d) { channel(d, 1)["name"] = channel(d, 0)["name"]; },
               "channels[1]: duplicate channel \"hips.pitch\""},
        BadMap{"two channels on one bone axis",
               [](json& d) {
                 channel(d, 1)["axis"] = "pitch";
                 channel(d, 1)["euler"] = "X";
               },
               "bone \"hips\" already has a pitch channel"},
        BadMap{"a channel on an unknown bone", [](json& d) { channel(d, 4)["bone"] = "tail"; },
               "is on unknown bone \"tail\""},
        BadMap{"a missing limit", [](json& d) { channel(d, 6).erase("min_degrees"); },
               "channels[6]: missing field \"min_degrees\""},
        BadMap{"a limit that is text", [](json& d) { channel(d, 6)["max_degrees"] = "ten"; },
               "channels[6].max_degrees must be a number"},
        BadMap{"a limit past 180 degrees", [](json& d) { channel(d, 7)["max_degrees"] = 200; },
               "outside [-180, 180]"},
        BadMap{"another format", [](json& d) { d["format"] = "blender-rig"; },
               "format is \"blender-rig\", expected \"dancevo-channel-map\""},
        BadMap{"a newer version", [](json& d) { d["version"] = 2; }, "version 2 is newer"},
        BadMap{"a huge version", [](json& d) { d["version"] = 4294967297ULL; }, "is newer"},
        BadMap{"version 0", [](json& d) { d["version"] = 0; }, "version 0 is not valid"},
        BadMap{"a missing name", [](json& d) { d.erase("name"); }, "missing field \"name\""},
        BadMap{"no Euler order", [](json& d) { d["rotation_mode"] = "XXZ"; },
               "rotation_mode \"XXZ\" is not an Euler order"},
        BadMap{"channels not an array", [](json& d) { d["channels"] = 34; },
               "channels must be an array"},
        BadMap{"a parent listed after its child",
               [](json& d) { std::swap(d["bones"][0], d["bones"][1]); },
               "parent \"hips\" of bone \"spine\" is not listed before it"},
        BadMap{"an unknown parent", [](json& d) { d["bones"][2]["parent"] = "pelvis"; },
               "parent \"pelvis\""},
        BadMap{"a duplicate bone", [](json& d) { d["bones"][2]["name"] = "spine"; },
               "bones[2]: duplicate bone \"spine\""},
        BadMap{"a bone with no length",
               [](json& d) { d["bones"][3]["tail"] = d["bones"][3]["head"]; },
               "bone \"neck\" has no length"},
        BadMap{"a z_axis along the bone",
               [](json& d) {
                 d["bones"][1]["z_axis"] = {0, 0, 2};
               },
               "z_axis of bone \"spine\" is zero or along the bone"},
        BadMap{"a zero z_axis",
               [](json& d) {
                 d["bones"][1]["z_axis"] = {0, 0, 0};
               },
               "z_axis of bone \"spine\" is zero"},
        BadMap{"a head of two numbers",
               [](json& d) {
                 d["bones"][0]["head"] = {0, 1};
               },
               "bones[0].head must be an array of 3 numbers"},
        BadMap{"a document that is an array",
               [](json& d) {
                 d = json::array({1, 2});
               },
               "the document must be a JSON object"}),
    [](const testing::TestParamInfo<BadMap>& param_info) {
      std::string name;
      for (const char c : std::string(param_info.param.what)) {
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      }
      return name;
    });

TEST(MotionChannelMap, RejectsTextThatIsNotJson) {
  try {
    parse_channel_map("{\"format\": ", "broken.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "broken.json");
    EXPECT_NE(error.problem().find("not valid JSON"), std::string::npos) << error.problem();
  }
}

TEST(MotionChannelMap, RejectsNumbersBeyondADoubleWithTheirPlace) {
  std::string text(humanoid_34_json());
  const std::string key = "\"max_degrees\":";
  const auto limit = text.find(key) + key.size();
  text.replace(limit, text.find_first_of(",}\n", limit) - limit, " 1e999");
  try {
    parse_channel_map(text, "big.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "big.json");
    EXPECT_EQ(error.problem().rfind("channels[0].max_degrees: the number 1e999 (line ", 0), 0u)
        << error.problem();
  }
}

TEST(MotionChannelMap, FileErrorsNameTheFile) {
  const auto missing = std::filesystem::temp_directory_path() / "dancevo_no_such_map.json";
  std::filesystem::remove(missing);
  try {
    load_channel_map(missing);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), missing);
    EXPECT_EQ(error.problem(), "cannot open the file");
  }

  json document = json::parse(humanoid_34_json());
  document["channels"].erase(33);
  const auto bad = std::filesystem::temp_directory_path() / "dancevo_motion_bad_map.json";
  std::ofstream(bad) << document.dump();
  try {
    load_channel_map(bad);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), bad);
    EXPECT_EQ(std::string(error.what()), bad.string() + ": has 33 channels, expected 34");
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace dancevo::motion
