#pragma once
// A rig's rest skeleton as the grounding needs it: every bone's rest head and
// tail and its rest orientation, in the common space of the retargeting (the
// world: a target armature's object transform applied), with its parent.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/channel_map.hpp"

namespace dancevo::grounding {

using Vec3 = std::array<double, 3>;

struct RestBone {
  std::string name;
  int parent = -1;  // index of the parent in the same skeleton, -1 for a root
  Vec3 head{};      // metres
  Vec3 tail{};
  // Row-major 3x3 whose columns are the bone's X, Y (along the bone) and Z
  // axes, as motion::TargetRest::rotation.
  std::array<double, 9> rotation{};
};

struct RestSkeleton {
  std::vector<RestBone> bones;
  // The armature object's uniform scale: a pose bone's location is in its rest
  // axes times this (a Mixamo FBX import: 0.01, so a location of 1 is 1 cm).
  double scale = 1.0;

  std::optional<std::size_t> index(std::string_view name) const noexcept;
};

// InputError(source, ...) for an empty skeleton, an empty or repeated name, a
// parent index out of range, parents that form a cycle, a number that is not
// finite, or a scale that is not a positive finite number. (Rest orientations
// are checked by the retargeting, which refuses what is not a rotation.)
void check_skeleton(const RestSkeleton& skeleton, const std::filesystem::path& source);

// The dancer's own rig from its channel map, standing at the origin.
RestSkeleton dancer_skeleton(const motion::ChannelMap& body);

}  // namespace dancevo::grounding
