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

void read_header(const JsonReader& document, BoneMap& map) {
  if (!document.json().is_object()) document.fail("a bone map must be a JSON object");
  document.only_fields(
      {"format", "version", "name", "description", "rest", "keep_rest", "channels", "properties"});
  if (document.field("format").string() != kBoneMapFormat)
    document.fail("format must be \"" + std::string(kBoneMapFormat) + "\"");
  const json& version = document.field("version").json();
  if (!version.is_number_integer()) document.fail("version must be an integer");
  if (version.get<long long>() != kBoneMapVersion)
    document.fail("version " + std::to_string(version.get<long long>()) +
                  " is not supported (this build reads version " + std::to_string(kBoneMapVersion) +
                  ")");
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
  read_header(document, map);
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
  return document.dump(2) + "\n";
}

}  // namespace dancevo::motion
