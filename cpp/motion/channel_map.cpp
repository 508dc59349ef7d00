#include "motion/channel_map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/json_reader.hpp"

namespace dancevo::motion {

namespace {

using nlohmann::json;

std::array<double, 3> minus(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

double length(const std::array<double, 3>& v) { return std::hypot(v[0], v[1], v[2]); }

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// An array of three finite numbers ("head", "tail", "z_axis").
std::array<double, 3> vector3(const JsonReader& value) {
  if (!value.json().is_array() || value.json().size() != 3)
    value.fail_rule("must be an array of 3 numbers");
  return {value.element(0).finite_number(), value.element(1).finite_number(),
          value.element(2).finite_number()};
}

void read_header(const JsonReader& document, ChannelMap& map) {
  if (!document.json().is_object()) document.fail("the document must be a JSON object");
  const std::string format = document.field("format").string();
  if (format != kChannelMapFormat) {
    document.fail("format is \"" + format + "\", expected \"" + std::string(kChannelMapFormat) +
                  "\"");
  }
  const JsonReader version_field = document.field("version");  // the reader outlives the reference
  const json& version = version_field.json();
  if (!version.is_number_integer()) document.fail("version must be an integer");
  // Compared as a double so that a huge version cannot wrap around into a small int.
  const double number = version.get<double>();
  if (number < 1.0) document.fail("version " + version.dump() + " is not valid");
  if (number > kChannelMapVersion) {
    document.fail("version " + version.dump() + " is newer than this program reads (" +
                  std::to_string(kChannelMapVersion) + ")");
  }
  map.version = static_cast<int>(number);
  map.name = document.field("name").non_empty_string();
  if (document.has_field("description")) map.description = document.field("description").string();
  if (document.has_field("rest_pose")) map.rest_pose = document.field("rest_pose").string();
  map.rotation_mode = document.field("rotation_mode").string();
  std::string letters = map.rotation_mode;
  std::sort(letters.begin(), letters.end());
  if (letters != "XYZ") {
    document.fail("rotation_mode \"" + map.rotation_mode +
                  "\" is not an Euler order (a permutation of XYZ)");
  }
}

void read_bones(const JsonReader& document, ChannelMap& map) {
  const JsonReader bones = document.field("bones");
  if (bones.array_size() == 0) document.fail("bones must not be empty");
  std::set<std::string, std::less<>> seen;
  for (std::size_t i = 0; i < bones.array_size(); ++i) {
    const JsonReader entry = bones.element(i);
    entry.object();
    Bone bone;
    bone.name = entry.field("name").non_empty_string();
    if (seen.contains(bone.name)) entry.fail("duplicate bone \"" + bone.name + "\"");
    const JsonReader parent = entry.field("parent");
    if (parent.json().is_string()) {
      bone.parent = parent.string();
      // Parents first, so that the add-on can create the bones in file order.
      if (!seen.contains(bone.parent)) {
        entry.fail("parent \"" + bone.parent + "\" of bone \"" + bone.name +
                   "\" is not listed before it");
      }
    } else if (!parent.json().is_null()) {
      parent.fail_rule("must be a bone name or null");
    }
    bone.head = vector3(entry.field("head"));
    bone.tail = vector3(entry.field("tail"));
    bone.z_axis = vector3(entry.field("z_axis"));
    const auto along = minus(bone.tail, bone.head);
    if (length(along) < 1e-6) entry.fail("bone \"" + bone.name + "\" has no length");
    // align_roll needs a direction with a part across the bone.
    const double across = length(cross(along, bone.z_axis));
    if (across <= 1e-6 * length(along) * length(bone.z_axis)) {
      entry.fail("z_axis of bone \"" + bone.name + "\" is zero or along the bone");
    }
    seen.insert(bone.name);
    map.bones.push_back(std::move(bone));
  }
}

void read_channels(const JsonReader& document, ChannelMap& map) {
  const JsonReader channels = document.field("channels");
  if (channels.array_size() != kChannelCount) {
    document.fail("has " + std::to_string(channels.array_size()) + " channels, expected " +
                  std::to_string(kChannelCount));
  }
  std::set<std::string, std::less<>> names;
  std::set<std::pair<std::string, Axis>> bone_axes;
  for (std::size_t i = 0; i < channels.array_size(); ++i) {
    const JsonReader entry = channels.element(i);
    entry.object();
    Channel channel;
    channel.name = entry.field("name").non_empty_string();
    if (names.contains(channel.name)) {
      entry.fail("duplicate channel \"" + channel.name + "\"");
    }
    channel.bone = entry.field("bone").string();
    if (!map.bone_index(channel.bone)) {
      entry.fail("channel \"" + channel.name + "\" is on unknown bone \"" + channel.bone + "\"");
    }
    const std::string axis = entry.field("axis").string();
    const auto parsed_axis = axis_from_name(axis);
    if (!parsed_axis) {
      entry.fail("unknown axis \"" + axis + "\" (expected pitch, heading or roll)");
    }
    channel.axis = *parsed_axis;
    // The Euler letter is redundant on purpose: it spells out the convention for
    // readers of the file, and a mismatch shows the file was written with another.
    const std::string euler = entry.field("euler").string();
    const std::string expected_euler(1, euler_letter(channel.axis));
    if (euler != expected_euler) {
      entry.fail("axis " + axis + " is Euler " + expected_euler + ", not \"" + euler + "\"");
    }
    if (!bone_axes.emplace(channel.bone, channel.axis).second) {
      entry.fail("bone \"" + channel.bone + "\" already has a " + axis + " channel");
    }
    channel.min_degrees = entry.field("min_degrees").finite_number();
    channel.max_degrees = entry.field("max_degrees").finite_number();
    if (!(channel.min_degrees < channel.max_degrees)) {
      std::ostringstream problem;
      problem << "channel \"" << channel.name << "\" has min_degrees " << channel.min_degrees
              << " >= max_degrees " << channel.max_degrees;
      entry.fail(problem.str());
    }
    if (channel.min_degrees < -180.0 || channel.max_degrees > 180.0) {
      entry.fail("channel \"" + channel.name + "\" has limits outside [-180, 180]");
    }
    if (entry.has_field("positive")) channel.positive = entry.field("positive").string();
    names.insert(channel.name);
    map.channels.push_back(std::move(channel));
  }
}

}  // namespace

std::string_view axis_name(Axis axis) noexcept {
  switch (axis) {
    case Axis::pitch:
      return "pitch";
    case Axis::heading:
      return "heading";
    case Axis::roll:
      return "roll";
  }
  return "pitch";
}

std::optional<Axis> axis_from_name(std::string_view name) noexcept {
  for (const Axis axis : {Axis::pitch, Axis::heading, Axis::roll}) {
    if (axis_name(axis) == name) return axis;
  }
  return std::nullopt;
}

std::optional<std::size_t> ChannelMap::channel_index(std::string_view channel_name) const noexcept {
  const auto found = std::find_if(channels.begin(), channels.end(),
                                  [&](const Channel& c) { return c.name == channel_name; });
  if (found == channels.end()) return std::nullopt;
  return static_cast<std::size_t>(std::distance(channels.begin(), found));
}

std::optional<std::size_t> ChannelMap::bone_index(std::string_view bone_name) const noexcept {
  const auto found =
      std::find_if(bones.begin(), bones.end(), [&](const Bone& b) { return b.name == bone_name; });
  if (found == bones.end()) return std::nullopt;
  return static_cast<std::size_t>(std::distance(bones.begin(), found));
}

ChannelMap parse_channel_map(std::string_view json_text, const std::filesystem::path& source) {
  const json parsed = parse_json(json_text, source, "not valid JSON");
  const JsonReader document(parsed, source, "", JsonWording::sentences);
  ChannelMap map;
  try {
    read_header(document, map);
    read_bones(document, map);
    read_channels(document, map);
  } catch (const json::exception& error) {
    // Only reachable through a value nlohmann cannot convert (e.g. a version
    // beyond int); every expected problem is reported above with its place.
    document.fail(std::string("unreadable value: ") + error.what());
  }
  return map;
}

ChannelMap load_channel_map(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw InputError(path, "cannot read the file");
  return parse_channel_map(text, path);
}

}  // namespace dancevo::motion
