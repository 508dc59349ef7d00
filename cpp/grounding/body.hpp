#pragma once
// The rigid model of a body on the floor (GROUNDING.md, "The body"): which
// bones turn (those a bone map drives), which points of the body can touch the
// floor (a mesh's vertices, or the ends of the bones), which of them are the
// soles of each foot, and which bone carries the root motion. It poses all of
// them for one frame with the retargeting's own world turns (motion::Retargeter),
// so that the grounding sees exactly the pose a bake keys.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grounding/rest_skeleton.hpp"
#include "motion/bone_map.hpp"
#include "motion/channel_map.hpp"
#include "motion/retarget.hpp"

namespace dancevo::grounding {

// A point of the body surface at rest (metres, common space), moving rigidly
// with skeleton bone `bone`.
struct BodyPoint {
  std::size_t bone = 0;
  Vec3 rest{};
};

enum class Part { left_foot = 0, right_foot = 1, other = 2 };

class Body {
 public:
  // Every check of GROUNDING.md, "Bad skeletons", as InputError(source, ...):
  // a bone the map names that the skeleton lacks, a map without a root-motion
  // bone or without sole bones for a foot, a sole bone that does not follow its
  // leg, a point or sole below no bone of the root's, no point on a foot. With
  // `points` empty the points are the ends of the bones (see below); `floor`
  // empty: the lowest sole point's rest height.
  Body(const motion::ChannelMap& body, const motion::BoneMap& map, RestSkeleton skeleton,
       std::vector<BodyPoint> points, std::optional<double> floor,
       const std::filesystem::path& source, double facing_degrees);

  // One frame's pose, in the common space turned back by the facing (where
  // the retargeting works; heights are the same as in the world).
  struct Pose {
    std::vector<motion::Quaternion> turns;  // per carrier, its turn from rest
    std::vector<std::array<double, 9>> matrices;
    std::vector<Vec3> heads;  // per carrier, its posed head
    motion::Retargeter::Scratch scratch;
  };
  void pose(const double* frame_degrees, Pose& pose) const;
  // The same for a frame that differs from one posed before only in the
  // channels of the dancer bones from `from_bone` on: `dancer_turns` are that
  // pose's turns of the dancer's own bones before `from_bone` (the start of its
  // scratch.dancer_world), and only the bones from `from_bone` on are turned
  // again (the legs, for planted feet).
  void pose_from(const double* frame_degrees, std::size_t from_bone,
                 std::span<const motion::Quaternion> dancer_turns, Pose& pose) const;
  // How many turns of the dancer's own bones a pose holds, and whether
  // `other` turns them the same way (so that it can pose from this one's).
  std::size_t dancer_bone_count() const noexcept { return retargeter_.dancer_bone_count(); }
  bool turns_dancer_like(const Body& other) const noexcept {
    return retargeter_.turns_dancer_like(other.retargeter_);
  }
  // Whether `other` also has the same carriers at the same rest places, so
  // that its poses' turns and heads are this one's (only its points differ).
  bool same_bones(const Body& other) const noexcept;

  // The point groups: points of one part carried by one bone, as offsets from
  // the carrier's rest head, with a sphere around them (for pruning).
  struct Group {
    Part part = Part::other;
    std::size_t carrier = 0;
    std::vector<double> x, y, z;        // offsets, structure of arrays
    std::vector<std::size_t> original;  // each point's index in points()
    Vec3 centre{};
    double radius = 0.0;
  };
  const std::vector<Group>& groups() const noexcept { return groups_; }
  std::size_t carrier_count() const noexcept { return carriers_.size(); }
  std::size_t point_count() const noexcept { return point_count_; }

  double floor() const noexcept { return floor_; }
  double facing_radians() const noexcept { return facing_; }
  const std::string& root_bone() const noexcept { return root_name_; }
  double scale() const noexcept { return scale_; }
  // The root bone's rest orientation (turned back by the facing), and the
  // carrier whose turn moves its location's axes (its nearest driven strict
  // ancestor), or -1.
  const motion::Quaternion& root_rest() const noexcept { return root_rest_; }
  int root_parent_carrier() const noexcept { return root_parent_carrier_; }

  // The carrier whose turn is the dancer's bone `dancer_bone` (the map's
  // target of that bone's channels), or nullopt when the map drives none.
  std::optional<std::size_t> carrier_dancing(std::string_view dancer_bone) const;

  // World positions (x, y, z per point, in the order of the points given or
  // made) of every point at a pose, moved by a world translation.
  void world_points(const Pose& pose, const Vec3& translation, std::span<double> out) const;

 private:
  struct Carrier {
    int parent = -1;  // carrier index; -1: the top of the driven chain
    Vec3 rest_head{};
    Vec3 from_parent{};  // rest_head minus the parent's
  };

  // The carriers' matrices and heads from their turns.
  void place(Pose& pose) const;

  motion::Retargeter retargeter_;
  std::vector<Carrier> carriers_;   // the map's target bones, then one still carrier
  std::vector<std::size_t> order_;  // carriers, parents first
  std::vector<Group> groups_;       // soles first, then the rest lowest first
  std::size_t point_count_ = 0;
  double floor_ = 0.0;
  double facing_ = 0.0;
  double scale_ = 1.0;
  std::string root_name_;
  motion::Quaternion root_rest_{1.0, 0.0, 0.0, 0.0};
  int root_parent_carrier_ = -1;
  std::vector<std::string> dances_;  // per driven carrier, the dancer bone it dances
};

}  // namespace dancevo::grounding
