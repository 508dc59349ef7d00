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
#include "motion/json_reader.hpp"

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

void read_header(const JsonReader& reader, const json& document, ChannelMap& map) {
  if (!document.is_object()) reader.fail("the document must be a JSON object");
  const std::string format = reader.text(document, "document", "format");
  if (format != kChannelMapFormat) {
    reader.fail("format is \"" + format + "\", expected \"" + std::string(kChannelMapFormat) +
                "\"");
  }
  const json& version = reader.field(document, "document", "version");
  if (!version.is_number_integer()) reader.fail("version must be an integer");
  // Compared as a double so that a huge version cannot wrap around into a small int.
  const double number = version.get<double>();
  if (number < 1.0) reader.fail("version " + version.dump() + " is not valid");
  if (number > kChannelMapVersion) {
    reader.fail("version " + version.dump() + " is newer than this program reads (" +
                std::to_string(kChannelMapVersion) + ")");
  }
  map.version = static_cast<int>(number);
  map.name = reader.text(document, "document", "name");
  if (map.name.empty()) reader.fail("name must not be empty");
  map.description = reader.optional_text(document, "document", "description");
  map.rest_pose = reader.optional_text(document, "document", "rest_pose");
  map.rotation_mode = reader.text(document, "document", "rotation_mode");
  std::string letters = map.rotation_mode;
  std::sort(letters.begin(), letters.end());
  if (letters != "XYZ") {
    reader.fail("rotation_mode \"" + map.rotation_mode +
                "\" is not an Euler order (a permutation of XYZ)");
  }
}

void read_bones(const JsonReader& reader, const json& document, ChannelMap& map) {
  const json& bones = reader.array(document, "bones");
  if (bones.empty()) reader.fail("bones must not be empty");
  std::set<std::string, std::less<>> seen;
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const std::string where = "bones[" + std::to_string(i) + "]";
    const json& entry = bones[i];
    if (!entry.is_object()) reader.fail(where + " must be an object");
    Bone bone;
    bone.name = reader.name(entry, where, "name");
    if (seen.contains(bone.name)) reader.fail(where + ": duplicate bone \"" + bone.name + "\"");
    const json& parent = reader.field(entry, where, "parent");
    if (parent.is_string()) {
      bone.parent = parent.get<std::string>();
      // Parents first, so that the add-on can create the bones in file order.
      if (!seen.contains(bone.parent)) {
        reader.fail(where + ": parent \"" + bone.parent + "\" of bone \"" + bone.name +
                    "\" is not listed before it");
      }
    } else if (!parent.is_null()) {
      reader.fail(where + ".parent must be a bone name or null");
    }
    bone.head = reader.vector3(entry, where, "head");
    bone.tail = reader.vector3(entry, where, "tail");
    bone.z_axis = reader.vector3(entry, where, "z_axis");
    const auto along = minus(bone.tail, bone.head);
    if (length(along) < 1e-6) reader.fail(where + ": bone \"" + bone.name + "\" has no length");
    // align_roll needs a direction with a part across the bone.
    const double across = length(cross(along, bone.z_axis));
    if (across <= 1e-6 * length(along) * length(bone.z_axis)) {
      reader.fail(where + ": z_axis of bone \"" + bone.name + "\" is zero or along the bone");
    }
    seen.insert(bone.name);
    map.bones.push_back(std::move(bone));
  }
}

void read_channels(const JsonReader& reader, const json& document, ChannelMap& map) {
  const json& channels = reader.array(document, "channels");
  if (channels.size() != kChannelCount) {
    reader.fail("has " + std::to_string(channels.size()) + " channels, expected " +
                std::to_string(kChannelCount));
  }
  std::set<std::string, std::less<>> names;
  std::set<std::pair<std::string, Axis>> bone_axes;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string where = "channels[" + std::to_string(i) + "]";
    const json& entry = channels[i];
    if (!entry.is_object()) reader.fail(where + " must be an object");
    Channel channel;
    channel.name = reader.name(entry, where, "name");
    if (names.contains(channel.name)) {
      reader.fail(where + ": duplicate channel \"" + channel.name + "\"");
    }
    channel.bone = reader.text(entry, where, "bone");
    if (!map.bone_index(channel.bone)) {
      reader.fail(where + ": channel \"" + channel.name + "\" is on unknown bone \"" +
                  channel.bone + "\"");
    }
    const std::string axis = reader.text(entry, where, "axis");
    const auto parsed_axis = axis_from_name(axis);
    if (!parsed_axis) {
      reader.fail(where + ": unknown axis \"" + axis + "\" (expected pitch, heading or roll)");
    }
    channel.axis = *parsed_axis;
    // The Euler letter is redundant on purpose: it spells out the convention for
    // readers of the file, and a mismatch shows the file was written with another.
    const std::string euler = reader.text(entry, where, "euler");
    const std::string expected_euler(1, euler_letter(channel.axis));
    if (euler != expected_euler) {
      reader.fail(where + ": axis " + axis + " is Euler " + expected_euler + ", not \"" + euler +
                  "\"");
    }
    if (!bone_axes.emplace(channel.bone, channel.axis).second) {
      reader.fail(where + ": bone \"" + channel.bone + "\" already has a " + axis + " channel");
    }
    channel.min_degrees = reader.number(entry, where, "min_degrees");
    channel.max_degrees = reader.number(entry, where, "max_degrees");
    if (!(channel.min_degrees < channel.max_degrees)) {
      std::ostringstream problem;
      problem << where << ": channel \"" << channel.name << "\" has min_degrees "
              << channel.min_degrees << " >= max_degrees " << channel.max_degrees;
      reader.fail(problem.str());
    }
    if (channel.min_degrees < -180.0 || channel.max_degrees > 180.0) {
      reader.fail(where + ": channel \"" + channel.name + "\" has limits outside [-180, 180]");
    }
    channel.positive = reader.optional_text(entry, where, "positive");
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
  const JsonReader reader(source);
  const json document = reader.parse(json_text, "not valid JSON");
  ChannelMap map;
  try {
    read_header(reader, document, map);
    read_bones(reader, document, map);
    read_channels(reader, document, map);
  } catch (const json::exception& error) {
    // Only reachable through a value nlohmann cannot convert (e.g. a version
    // beyond int); every expected problem is reported above with its place.
    reader.fail(std::string("unreadable value: ") + error.what());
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
