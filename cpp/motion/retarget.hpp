#pragma once
// Rest-relative retargeting: the dancer's channel angles become local rotations
// of another rig's bones, so that every mapped bone turns the same way in the
// world whatever its rest orientation (roll, pointing direction). The math is
// in cpp/motion/BONE_MAPS.md, "How rest poses are handled".
#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motion/bone_map.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::motion {

// A unit quaternion (w, x, y, z), Blender's component order.
using Quaternion = std::array<double, 4>;

// One target bone's rest, in the common space (BONE_MAPS.md: world space, the
// armature object's rotation included): `rotation` is row-major 3x3 whose
// columns are the bone's X, Y (along the bone) and Z axes. `ancestor` is the
// index, in the same list, of the nearest ancestor of this bone that the map
// drives too, or -1 if none.
struct TargetRest {
  std::array<double, 9> rotation{};
  int ancestor = -1;
};

class Retargeter {
 public:
  // `rests` lists map.target_bones() in that order. InputError(source, ...)
  // names the bone whose rest is not a rotation or whose ancestor is wrong.
  // `facing_degrees` is the way the target faces, counter-clockwise about the
  // common space's +Z from -Y (the dancer's facing): 90 faces +X, 180 faces +Y.
  // The common space is turned by it (BONE_MAPS.md, "Facing"), so the dance
  // turns with the character instead of facing -Y.
  Retargeter(const ChannelMap& body, const BoneMap& map, std::span<const TargetRest> rests,
             const std::filesystem::path& source, double facing_degrees = 0.0);

  std::size_t bone_count() const noexcept { return targets_.size(); }
  const std::vector<std::string>& bone_names() const noexcept { return names_; }

  // degrees: frames x kChannelCount (row-major, the dancer's pose-bone Euler
  // angles); out: frames x bone_count() x 4 quaternions, sign-continuous from
  // frame to frame. Sizes are checked (std::invalid_argument).
  void retarget(std::span<const double> degrees, std::span<double> out) const;

 private:
  struct Row {
    std::size_t channel = 0;
    std::size_t axis = 0;
    double sign = 1.0;
    double min_degrees = 0.0;
    double max_degrees = 0.0;
  };
  struct Target {
    std::size_t dancer_bone = 0;
    int ancestor = -1;
    Quaternion rest{};       // target rest orientation
    Quaternion alignment{};  // turns the target's rest direction onto the dancer's
    std::vector<Row> rows;
  };

  std::vector<Quaternion> dancer_rest_;
  std::vector<int> dancer_parent_;
  std::array<std::size_t, 3> euler_order_{};  // axes in the order they apply
  std::vector<Target> targets_;
  // Channels of dancer bones that no target takes: they still turn the bones
  // below them (a rig without a neck keeps the head's direction).
  std::vector<std::pair<std::size_t, Row>> free_rows_;
  std::vector<std::string> names_;
};

// Number of values a pose bone of `mode` keys: 4 for "QUATERNION" and
// "AXIS_ANGLE", 3 for an Euler order ("XYZ" .. "ZYX"); std::invalid_argument else.
std::size_t rotation_value_count(std::string_view mode);

// quaternions: frames x 4 (one bone); out: frames x rotation_value_count(mode),
// Blender's layout for that mode, in radians, continuous from frame to frame
// (Euler angles unwrapped, the equivalent solution nearest the previous frame).
void quaternions_to_mode(std::span<const double> quaternions, std::string_view mode,
                         std::span<double> out);

// Blender's Euler convention: `order` lists the axes in the order they apply
// ("YXZ": R = Rz * Rx * Ry). Angles in radians, indexed X, Y, Z.
Quaternion quaternion_from_euler(const std::array<double, 3>& radians, std::string_view order);

}  // namespace dancevo::motion
