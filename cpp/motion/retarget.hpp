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

// A rest matrix handed over (row-major, columns X, Y, Z) made exactly
// orthonormal (Y kept, Z made square to it), or InputError(source, ...)
// naming `bone` when it is not close to a rotation (a scaled, sheared or
// mirrored armature).
Quaternion rest_orientation(const std::array<double, 9>& matrix, const std::string& bone,
                            const std::filesystem::path& source);

// The rest frame of a bone of the dancer's channel map as Blender builds it:
// Y from head to tail, Z turned toward z_axis (EditBone.align_roll), X = Y x Z.
Quaternion dancer_bone_rest(const Bone& bone);

class Retargeter {
 public:
  // What one frame's turns need besides the map; reused from frame to frame.
  struct Scratch {
    std::vector<double> half_angles, sines, cosines;
    std::vector<Quaternion> dancer_world;
  };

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

  // One frame (kChannelCount angles): every mapped bone's turn from its rest,
  // D_k A_t of BONE_MAPS.md step 3, in the common space turned back by the
  // facing (the space the rests were brought into). out: bone_count() values.
  // The forward kinematics of cpp/grounding stands on this.
  void world_turns(std::span<const double> frame_degrees, std::span<Quaternion> out,
                   Scratch& scratch) const;

  // world_turns for a frame that differs from one turned before only in the
  // channels of the dancer bones from `from_bone` on (the channel map's order,
  // parents first): `dancer_world` holds that frame's turns D_k of the dancer
  // bones before `from_bone` (the start of what world_turns leaves in
  // scratch.dancer_world), and only the bones from `from_bone` on are turned again. The grounding
  // re-poses the legs alone this way, the upper body being as danced.
  void world_turns_from(std::span<const double> frame_degrees, std::size_t from_bone,
                        std::span<const Quaternion> dancer_world, std::span<Quaternion> out,
                        Scratch& scratch) const;

  // The number of the dancer's bones (D_k per frame), and whether `other`
  // turns them the same way (the same channels, axes, signs and limits), so
  // that it can be handed this one's D_k.
  std::size_t dancer_bone_count() const noexcept { return dancer_rest_.size(); }
  bool turns_dancer_like(const Retargeter& other) const noexcept;

  // Index of each bone's nearest mapped ancestor (as given), or -1.
  int ancestor(std::size_t bone) const noexcept { return targets_[bone].ancestor; }

 private:
  // A channel's contribution to one Euler angle of its dancer bone.
  struct Row {
    std::size_t channel = 0;
    std::size_t slot = 0;  // the (dancer bone, axis) slot it adds to
    double sign = 1.0;
    double min_degrees = 0.0;
    double max_degrees = 0.0;
    friend bool operator==(const Row&, const Row&) = default;
  };
  // One turning axis of a dancer bone, rotated into the world by the bone's
  // rest: R E R^-1, for E the Euler rotation about X, Y, Z in the channel
  // map's order, is the product of turns about the rest-rotated axes.
  struct Slot {
    std::size_t dancer_bone = 0;
    std::array<double, 3> world_axis{};
    friend bool operator==(const Slot&, const Slot&) = default;
  };
  struct Target {
    std::size_t dancer_bone = 0;
    int ancestor = -1;
    Quaternion rest{};       // target rest orientation
    Quaternion alignment{};  // turns the target's rest direction onto the dancer's
    bool aligned = false;    // alignment is not the identity (a product with it is skipped)
  };

  // D_k of the dancer bones from `from_bone` on at one frame, into
  // scratch.dancer_world (whose other entries must hold that frame's already).
  void dancer_turns(const double* frame_degrees, Scratch& scratch, std::size_t from_bone = 0) const;
  void target_turns(const Scratch& scratch, std::span<Quaternion> out) const;

  std::vector<Quaternion> dancer_rest_;
  std::vector<int> dancer_parent_;
  std::vector<Slot> slots_;              // dancer bone after dancer bone, each in the Euler order
  std::vector<std::size_t> first_slot_;  // per dancer bone, then the end
  std::vector<std::size_t> first_row_;   // the same for rows (in slot order), then the end
  std::vector<Row> rows_;  // every channel the map turns a target with, and those of free
                           // dancer bones (no target), which still turn the bones below them
  std::vector<Target> targets_;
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
