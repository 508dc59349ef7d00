#pragma once
// Which bone of another rig each of the dancer's 34 channels drives, and how,
// and which bones carry the dance's root motion: the "dancevo-bone-map" JSON
// format (versions 1 and 2, cpp/motion/BONE_MAPS.md). A map is data;
// retarget.hpp does the rotation math with it, cpp/grounding the root motion.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "motion/channel_map.hpp"

namespace dancevo::motion {

inline constexpr std::string_view kBoneMapFormat = "dancevo-bone-map";
inline constexpr int kBoneMapVersion = 2;  // the version written; 1 and 2 are read

// What angle 0 on every channel means on the target rig.
enum class RestAlignment {
  dancer,  // each mapped bone first turns to point the way the dancer's rest bone points
  target,  // the target's own rest pose (only the rotations are carried over)
};

// One channel's row: the channel's (clamped) angle times `sign` turns the
// target bone about the dancer bone's rest axis `axis` (0 X, 1 Y, 2 Z).
struct BoneMapChannel {
  std::string channel;  // a channel name of the channel map, e.g. "upper_arm.L.pitch"
  std::string bone;     // target bone; empty = the channel is left out of the bake
  std::size_t axis = 0;
  int sign = 1;
  double min_degrees = -180.0;  // the channel's angle is clamped to [min, max] first
  double max_degrees = 180.0;
};

// A custom property the bake sets and keys on a target pose bone, e.g. a
// Rigify limb's "IK_FK" = 1 so that the FK controls the bake keys take effect.
struct BoneMapProperty {
  std::string bone;
  std::string property;
  double value = 0.0;
};

// A bone whose rest head and tail are sole points of a foot: the ends the
// grounding keeps on the floor. It moves rigidly with `follows` (empty: with
// itself, through its parents), which lets a sole bone that a rig moves by a
// constraint (Rigify's ORG-heel.02.L, copying foot_fk.L) name what it copies.
struct SoleBone {
  std::string bone;
  std::string follows;
  friend bool operator==(const SoleBone&, const SoleBone&) = default;
};

// Where the dance's root motion goes (version 2's "root_motion"; for version
// 1 files, and version 2 files without it, the default of BONE_MAPS.md: the
// bone taking the hips channels, and the bones taking foot.L's and foot.R's).
struct RootMotionBones {
  std::string bone;                 // gets the location keys; empty: the map has no root
  std::vector<SoleBone> left_foot;  // empty: no left sole (grounding refuses such a map)
  std::vector<SoleBone> right_foot;
  friend bool operator==(const RootMotionBones&, const RootMotionBones&) = default;
};

// The dancer bones the root-motion default and the grounding start from
// (humanoid-34's names): the root, and the left and right foot.
inline constexpr std::string_view kDancerRootBone = "hips";
inline constexpr std::array<std::string_view, 2> kDancerFeet{"foot.L", "foot.R"};

struct BoneMap {
  std::string name;
  std::string description;
  RestAlignment rest = RestAlignment::dancer;
  // Target bones that keep their own rest direction even when rest is dancer:
  // controls whose direction means nothing, e.g. Rigify's horizontal "torso".
  std::vector<std::string> keep_rest;
  std::vector<BoneMapChannel> channels;  // exactly kChannelCount, in the channel map's order
  std::vector<BoneMapProperty> properties;
  RootMotionBones root_motion;

  // The target bones in order of first appearance (each once).
  std::vector<std::string> target_bones() const;
  // Whether `bone` starts from the dancer's rest direction (see RestAlignment).
  bool aligns_to_dancer(std::string_view bone) const;
};

// Parses and checks a bone-map document (version 1 or 2) against `body` (the
// dancer's channel map). Rows may come in any order; they are returned in
// channel order. root_motion is the file's or, when it has none, the default.
// Throws InputError(source, problem) naming the place, e.g.
// "channels[4] (\"spine.roll\"): sign must be 1 or -1, not 2".
BoneMap parse_bone_map(std::string_view json_text, const std::filesystem::path& source,
                       const ChannelMap& body);

// Reads and parses a bone-map file (InputError(path, ...) when unreadable or bad).
BoneMap load_bone_map(const std::filesystem::path& path, const ChannelMap& body);

// The document of a map as version 2, pretty-printed (parse_bone_map reads it
// back equal); root_motion is written whenever it names a bone and both soles.
std::string bone_map_to_json(const BoneMap& map);

std::string_view rest_alignment_name(RestAlignment rest) noexcept;

}  // namespace dancevo::motion
