#include "motion/bone_map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/json_reader.hpp"

namespace dancevo::motion {

namespace {

using nlohmann::json;

constexpr std::string_view kAxisLetters = "XYZ";

// The version read (1 or 2): only version 2 has "root_motion".
int read_header(const JsonReader& document, BoneMap& map) {
  if (!document.json().is_object()) document.fail("a bone map must be a JSON object");
  const JsonReader version_field = document.field("version");  // the reader outlives the reference
  const json& version = version_field.json();
  if (!version.is_number_integer()) document.fail("version must be an integer");
  const long long number = version.get<long long>();
  if (number != 1 && number != kBoneMapVersion)
    document.fail("version " + std::to_string(number) +
                  " is not supported (this build reads versions 1 and " +
                  std::to_string(kBoneMapVersion) + ")");
  if (number == 1)
    document.only_fields({"format", "version", "name", "description", "rest", "keep_rest",
                          "channels", "properties"});
  else
    document.only_fields({"format", "version", "name", "description", "rest", "keep_rest",
                          "channels", "properties", "root_motion"});
  if (document.field("format").string() != kBoneMapFormat)
    document.fail("format must be \"" + std::string(kBoneMapFormat) + "\"");
  map.name = document.field("name").non_empty_string();
  if (document.has_field("description")) map.description = document.field("description").string();
  if (document.has_field("rest")) {
    const std::string rest = document.field("rest").string();
    if (rest == "dancer")
      map.rest = RestAlignment::dancer;
    else if (rest == "target")
      map.rest = RestAlignment::target;
    else
      document.fail("rest must be \"dancer\" or \"target\", not \"" + rest + "\"");
  }
  return static_cast<int>(number);
}

BoneMapChannel read_row(const JsonReader& row, const ChannelMap& body, std::size_t& channel_index) {
  row.object();
  row.only_fields({"channel", "bone", "axis", "sign", "min_degrees", "max_degrees"});
  BoneMapChannel result;
  result.channel = row.field("channel").non_empty_string();
  const auto index = body.channel_index(result.channel);
  if (!index) row.fail("\"" + result.channel + "\" is not a channel of " + body.name);
  channel_index = *index;
  const JsonReader here = row.noted("\"" + result.channel + "\"");
  const JsonReader bone = here.field("bone");
  if (bone.json().is_null()) {
    result.bone.clear();
  } else if (bone.json().is_string() && !bone.string().empty()) {
    result.bone = bone.string();
  } else {
    bone.fail_rule("must be a bone name, or null to leave the channel out");
  }
  const JsonReader axis_field = here.field("axis");
  const std::string axis = axis_field.string();
  if (axis.size() != 1 || kAxisLetters.find(axis[0]) == std::string_view::npos)
    axis_field.fail_rule("must be \"X\", \"Y\" or \"Z\", not \"" + axis + "\"");
  result.axis = kAxisLetters.find(axis[0]);
  const JsonReader sign_field = here.field("sign");
  const json& sign = sign_field.json();
  if (!sign.is_number_integer() || (sign.get<long long>() != 1 && sign.get<long long>() != -1))
    sign_field.fail_rule("must be 1 or -1, not " + sign.dump());
  result.sign = static_cast<int>(sign.get<long long>());
  result.min_degrees = here.field("min_degrees").finite_number();
  result.max_degrees = here.field("max_degrees").finite_number();
  for (const double limit : {result.min_degrees, result.max_degrees})
    if (limit < -180.0 || limit > 180.0)
      here.fail("limit " + json(limit).dump() + " is outside [-180, 180]");
  if (result.min_degrees >= result.max_degrees)
    here.fail("min_degrees " + json(result.min_degrees).dump() + " >= max_degrees " +
              json(result.max_degrees).dump());
  return result;
}

// One target bone takes the channels of one dancer bone, each axis once: the
// rest-relative math (BONE_MAPS.md) needs one dancer rest frame per target bone.
void check_targets(const JsonReader& document, const BoneMap& map, const ChannelMap& body) {
  std::map<std::string, std::string> dancer_bone_of;
  std::set<std::pair<std::string, std::size_t>> axes;
  for (std::size_t i = 0; i < map.channels.size(); ++i) {
    const BoneMapChannel& row = map.channels[i];
    if (row.bone.empty()) continue;
    const std::string& dancer_bone = body.channels[i].bone;
    const std::string where = "channel \"" + row.channel + "\"";
    const auto [found, fresh] = dancer_bone_of.emplace(row.bone, dancer_bone);
    if (!fresh && found->second != dancer_bone)
      document.fail(where + ": target bone \"" + row.bone + "\" already takes the channels of \"" +
                    found->second + "\"; one target bone follows one dancer bone");
    if (!axes.emplace(row.bone, row.axis).second)
      document.fail(where + ": two channels turn \"" + row.bone + "\" about " +
                    std::string(1, kAxisLetters[row.axis]));
  }
  std::map<std::string, std::string> target_of;
  for (const auto& [target, dancer_bone] : dancer_bone_of) {
    const auto [found, fresh] = target_of.emplace(dancer_bone, target);
    if (!fresh)
      document.fail("dancer bone \"" + dancer_bone + "\" is mapped onto two target bones, \"" +
                    found->second + "\" and \"" + target + "\"");
  }
}

std::vector<BoneMapProperty> read_properties(const JsonReader& document) {
  std::vector<BoneMapProperty> result;
  const auto list = document.optional_field("properties");
  if (!list) return result;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < list->array_size(); ++i) {
    const JsonReader entry = list->element(i);
    entry.object();
    entry.only_fields({"bone", "property", "value"});
    BoneMapProperty property{entry.field("bone").non_empty_string(),
                             entry.field("property").non_empty_string(),
                             entry.field("value").finite_number()};
    if (!seen.emplace(property.bone, property.property).second)
      entry.fail("\"" + property.bone + "\" [\"" + property.property + "\"] is set twice");
    result.push_back(std::move(property));
  }
  return result;
}

std::vector<std::string> read_keep_rest(const JsonReader& document, const BoneMap& map) {
  std::vector<std::string> result;
  const auto list = document.optional_field("keep_rest");
  if (!list) return result;
  if (!list->json().is_array()) list->fail_rule("must be an array of target bone names");
  const auto targets = map.target_bones();
  for (std::size_t i = 0; i < list->array_size(); ++i) {
    const JsonReader entry = list->element(i);
    const std::string bone = entry.string();
    if (std::find(targets.begin(), targets.end(), bone) == targets.end())
      entry.fail("\"" + bone + "\" is not a target bone of this map");
    if (std::find(result.begin(), result.end(), bone) != result.end())
      entry.fail("\"" + bone + "\" is listed twice");
    result.push_back(bone);
  }
  return result;
}

// The target bone of a dancer bone's channels, or "" (all its rows null).
std::string target_of(const BoneMap& map, const ChannelMap& body, std::string_view dancer_bone) {
  for (std::size_t i = 0; i < map.channels.size(); ++i)
    if (body.channels[i].bone == dancer_bone && !map.channels[i].bone.empty())
      return map.channels[i].bone;
  return {};
}

// BONE_MAPS.md, "Root motion": without "root_motion", the bone of the hips
// channels moves, and the bones of foot.L's and foot.R's channels are the soles.
RootMotionBones default_root_motion(const BoneMap& map, const ChannelMap& body) {
  RootMotionBones root;
  root.bone = target_of(map, body, kDancerRootBone);
  for (const auto& [dancer_foot, sole] :
       {std::pair{kDancerFeet[0], &root.left_foot}, std::pair{kDancerFeet[1], &root.right_foot}}) {
    const std::string bone = target_of(map, body, dancer_foot);
    if (!bone.empty()) sole->push_back({bone, ""});
  }
  return root;
}

std::vector<SoleBone> read_sole(const JsonReader& list, std::set<std::string>& seen) {
  if (!list.json().is_array() || list.json().empty())
    list.fail_rule("must be a non-empty array of bone names (the foot's sole bones)");
  std::vector<SoleBone> sole;
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonReader entry = list.element(i);
    SoleBone bone;
    if (entry.json().is_string()) {
      bone.bone = entry.non_empty_string();
    } else if (entry.json().is_object()) {
      entry.only_fields({"bone", "follows"});
      bone.bone = entry.field("bone").non_empty_string();
      bone.follows = entry.field("follows").non_empty_string();
    } else {
      entry.fail_rule("must be a bone name or {\"bone\": ..., \"follows\": ...}");
    }
    if (!seen.insert(bone.bone).second)
      entry.fail("\"" + bone.bone + "\" is listed twice in the soles");
    sole.push_back(std::move(bone));
  }
  return sole;
}

RootMotionBones read_root_motion(const JsonReader& document, int version, const BoneMap& map,
                                 const ChannelMap& body) {
  if (version < 2 || !document.has_field("root_motion")) return default_root_motion(map, body);
  const JsonReader root = document.field("root_motion");
  root.object();
  root.only_fields({"bone", "left_foot", "right_foot"});
  RootMotionBones result;
  result.bone = root.field("bone").non_empty_string();
  std::set<std::string> seen;
  result.left_foot = read_sole(root.field("left_foot"), seen);
  result.right_foot = read_sole(root.field("right_foot"), seen);
  if (seen.count(result.bone))
    root.fail("\"" + result.bone +
              "\" is the root-motion bone and a sole bone; the root carries the feet");
  return result;
}

json sole_to_json(const std::vector<SoleBone>& sole) {
  json list = json::array();
  for (const auto& bone : sole)
    list.push_back(bone.follows.empty() ? json(bone.bone)
                                        : json{{"bone", bone.bone}, {"follows", bone.follows}});
  return list;
}

}  // namespace

bool BoneMap::aligns_to_dancer(std::string_view bone) const {
  return rest == RestAlignment::dancer &&
         std::find(keep_rest.begin(), keep_rest.end(), bone) == keep_rest.end();
}

std::vector<std::string> BoneMap::target_bones() const {
  std::vector<std::string> bones;
  for (const auto& row : channels)
    if (!row.bone.empty() && std::find(bones.begin(), bones.end(), row.bone) == bones.end())
      bones.push_back(row.bone);
  return bones;
}

std::string_view rest_alignment_name(RestAlignment rest) noexcept {
  return rest == RestAlignment::dancer ? "dancer" : "target";
}

BoneMap parse_bone_map(std::string_view json_text, const std::filesystem::path& source,
                       const ChannelMap& body) {
  const json parsed = parse_json(json_text, source);
  const JsonReader document(parsed, source, "", JsonWording::sentences);
  BoneMap map;
  const int version = read_header(document, map);
  const JsonReader rows = document.field("channels");
  std::vector<std::optional<BoneMapChannel>> ordered(body.channels.size());
  for (std::size_t i = 0; i < rows.array_size(); ++i) {
    std::size_t index = 0;
    BoneMapChannel row = read_row(rows.element(i), body, index);
    if (ordered[index]) rows.element(i).fail("channel \"" + row.channel + "\" is listed twice");
    ordered[index] = std::move(row);
  }
  std::string missing;
  for (std::size_t i = 0; i < ordered.size(); ++i)
    if (!ordered[i]) missing += (missing.empty() ? "\"" : ", \"") + body.channels[i].name + "\"";
  if (!missing.empty())
    rows.fail("no row for " + missing +
              " (every channel needs a row; bone null "
              "leaves it out)");
  for (auto& row : ordered) map.channels.push_back(std::move(*row));
  check_targets(document, map, body);
  map.properties = read_properties(document);
  map.keep_rest = read_keep_rest(document, map);
  map.root_motion = read_root_motion(document, version, map, body);
  return map;
}

BoneMap load_bone_map(const std::filesystem::path& path, const ChannelMap& body) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open the bone map");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InputError(path, "cannot read the bone map");
  return parse_bone_map(text.str(), path, body);
}

std::string bone_map_to_json(const BoneMap& map) {
  json rows = json::array();
  for (const auto& row : map.channels)
    rows.push_back({{"channel", row.channel},
                    {"bone", row.bone.empty() ? json(nullptr) : json(row.bone)},
                    {"axis", std::string(1, kAxisLetters[row.axis])},
                    {"sign", row.sign},
                    {"min_degrees", row.min_degrees},
                    {"max_degrees", row.max_degrees}});
  json properties = json::array();
  for (const auto& property : map.properties)
    properties.push_back(
        {{"bone", property.bone}, {"property", property.property}, {"value", property.value}});
  json document = {{"format", kBoneMapFormat},
                   {"version", kBoneMapVersion},
                   {"name", map.name},
                   {"description", map.description},
                   {"rest", rest_alignment_name(map.rest)},
                   {"channels", rows}};
  if (!properties.empty()) document["properties"] = properties;
  if (!map.keep_rest.empty()) document["keep_rest"] = map.keep_rest;
  const RootMotionBones& root = map.root_motion;
  if (!root.bone.empty() && !root.left_foot.empty() && !root.right_foot.empty())
    document["root_motion"] = {{"bone", root.bone},
                               {"left_foot", sole_to_json(root.left_foot)},
                               {"right_foot", sole_to_json(root.right_foot)}};
  return document.dump(2) + "\n";
}

}  // namespace dancevo::motion
