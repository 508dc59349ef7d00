#pragma once
// The body a dancer's network drives, as data: the bones of the rig and the 34
// joint rotation axes ("channels") with their limits. The add-on builds its rig
// from the same JSON file, so the core and Blender can never disagree about which
// output moves which bone. Format and table: cpp/motion/CHANNELS.md.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dancevo::motion {

// The humanoid body's channel count, and so a dancer network's output count
// (one per channel): the one home of this number. formats::dancer_shape, the
// command line and the Python module (_core.CHANNEL_COUNT) refer to it.
inline constexpr std::size_t kChannelCount = 34;

// The "format" and newest "version" of channel-map files this code reads.
inline constexpr std::string_view kChannelMapFormat = "dancevo-channel-map";
inline constexpr int kChannelMapVersion = 1;

// Which way a channel turns its bone. Blender bones point along their local +Y,
// so twisting around the bone itself is the Euler Y angle (heading), bending
// about the bone's local X is the Euler X angle (pitch) and bending about its
// local Z is the Euler Z angle (roll).
enum class Axis { pitch, heading, roll };

// 0 for X, 1 for Y, 2 for Z: the index into a Blender pose bone's rotation_euler.
constexpr std::size_t euler_index(Axis axis) noexcept {
  switch (axis) {
    case Axis::pitch:
      return 0;
    case Axis::heading:
      return 1;
    case Axis::roll:
      return 2;
  }
  return 0;
}
constexpr char euler_letter(Axis axis) noexcept { return "XYZ"[euler_index(axis)]; }
std::string_view axis_name(Axis axis) noexcept;
std::optional<Axis> axis_from_name(std::string_view name) noexcept;

// A bone of the rest pose, in Blender's world coordinates (metres, +Z up, the
// dancer facing -Y). `z_axis` fixes the bone's roll: the add-on passes it to
// EditBone.align_roll, which turns the bone's local Z toward it (the part of it
// across the bone). Bones are listed parents first.
struct Bone {
  std::string name;
  std::string parent;  // empty for the root
  std::array<double, 3> head{};
  std::array<double, 3> tail{};
  std::array<double, 3> z_axis{};
};

// One network output's joint axis. Angles are the pose bone's Euler angle in
// degrees; 0 is the rest pose; min_degrees < max_degrees.
struct Channel {
  std::string name;  // e.g. "upper_arm.L.pitch"
  std::string bone;  // a Bone::name of the same map
  Axis axis = Axis::pitch;
  double min_degrees = 0.0;
  double max_degrees = 0.0;
  std::string positive;  // what a positive angle does, for people (may be empty)

  double middle_degrees() const noexcept { return 0.5 * (min_degrees + max_degrees); }
  double half_range_degrees() const noexcept { return 0.5 * (max_degrees - min_degrees); }
};

struct ChannelMap {
  int version = kChannelMapVersion;
  std::string name;           // e.g. "humanoid-34"; dancer files refer to it
  std::string description;    // free text
  std::string rest_pose;      // free text: what angle 0 everywhere looks like
  std::string rotation_mode;  // Blender pose-bone rotation_mode, a permutation of "XYZ"
  std::vector<Bone> bones;
  std::vector<Channel> channels;  // exactly kChannelCount, in network-output order

  // The position of a channel or a bone by name, or nullopt.
  std::optional<std::size_t> channel_index(std::string_view channel_name) const noexcept;
  std::optional<std::size_t> bone_index(std::string_view bone_name) const noexcept;
};

// Parses and checks a channel-map document. `source` only names where the text
// came from in errors. Throws dancevo::InputError(source, problem) for text that
// is not JSON, a missing or mistyped field, a wrong format or a newer version, a
// channel count other than kChannelCount, min >= max, an angle outside
// [-180, 180], an unknown axis, an Euler letter that does not match the axis, a
// duplicate channel name or bone-and-axis pair, a channel on an unknown bone, a
// duplicate bone, a parent not listed before its child, a zero-length bone or a
// z_axis along the bone, and any number that is not finite.
ChannelMap parse_channel_map(std::string_view json_text, const std::filesystem::path& source);

// Reads and parses a channel-map file; InputError(path, ...) when it cannot be
// read or is bad (see parse_channel_map).
ChannelMap load_channel_map(const std::filesystem::path& path);

}  // namespace dancevo::motion
