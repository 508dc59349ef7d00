#include "grounding/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include "common/errors.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

namespace {

namespace rotation = motion::rotation;
using motion::Quaternion;

constexpr std::array<const char*, 2> kSideNames{"left", "right"};

motion::Quaternion unturn_of(double facing_degrees) {
  return rotation::axis_angle(2, -facing_degrees * std::numbers::pi / 180.0);
}

// The map's target bones in the skeleton, each with its nearest driven
// ancestor: what the retargeting needs (the same as the bake hands it).
std::vector<motion::TargetRest> target_rests(const motion::BoneMap& map,
                                             const RestSkeleton& skeleton,
                                             const std::filesystem::path& source) {
  check_skeleton(skeleton, source);
  const std::vector<std::string> names = map.target_bones();
  std::string missing;
  std::map<std::size_t, int> target_of_bone;
  for (std::size_t t = 0; t < names.size(); ++t) {
    const auto bone = skeleton.index(names[t]);
    if (!bone)
      missing += (missing.empty() ? "\"" : ", \"") + names[t] + "\"";
    else
      target_of_bone[*bone] = static_cast<int>(t);
  }
  if (!missing.empty())
    throw InputError(
        source, "the bone map \"" + map.name + "\" names bones the skeleton lacks: " + missing);
  std::vector<motion::TargetRest> rests(names.size());
  for (std::size_t t = 0; t < names.size(); ++t) {
    const RestBone& bone = skeleton.bones[*skeleton.index(names[t])];
    rests[t].rotation = bone.rotation;
    for (int at = bone.parent; at >= 0; at = skeleton.bones[static_cast<std::size_t>(at)].parent) {
      const auto found = target_of_bone.find(static_cast<std::size_t>(at));
      if (found != target_of_bone.end()) {
        rests[t].ancestor = found->second;
        break;
      }
    }
  }
  return rests;
}

// Whether `ancestor` is `bone` or above it.
bool is_at_or_below(const RestSkeleton& skeleton, std::size_t bone, std::size_t ancestor) {
  for (int at = static_cast<int>(bone); at >= 0;
       at = skeleton.bones[static_cast<std::size_t>(at)].parent)
    if (static_cast<std::size_t>(at) == ancestor) return true;
  return false;
}

}  // namespace

Body::Body(const motion::ChannelMap& body, const motion::BoneMap& map, RestSkeleton skeleton,
           std::vector<BodyPoint> points, std::optional<double> floor,
           const std::filesystem::path& source, double facing_degrees)
    : retargeter_(body, map, target_rests(map, skeleton, source), source, facing_degrees),
      facing_(facing_degrees * std::numbers::pi / 180.0),
      scale_(skeleton.scale) {
  const Quaternion unturn = unturn_of(facing_degrees);
  const std::vector<std::string> names = map.target_bones();
  const std::size_t still = names.size();  // the carrier of bones no driven bone is above

  // The dancer bone each target follows, and the carrier of every skeleton bone.
  dances_.assign(names.size(), std::string());
  for (std::size_t c = 0; c < map.channels.size(); ++c)
    for (std::size_t t = 0; t < names.size(); ++t)
      if (map.channels[c].bone == names[t]) dances_[t] = body.channels[c].bone;
  std::vector<std::size_t> carrier_of(skeleton.bones.size(), still);
  for (std::size_t b = 0; b < skeleton.bones.size(); ++b)
    for (int at = static_cast<int>(b); at >= 0;
         at = skeleton.bones[static_cast<std::size_t>(at)].parent) {
      const auto found =
          std::find(names.begin(), names.end(), skeleton.bones[static_cast<std::size_t>(at)].name);
      if (found != names.end()) {
        carrier_of[b] = static_cast<std::size_t>(found - names.begin());
        break;
      }
    }

  for (std::size_t t = 0; t <= still; ++t) {
    Carrier carrier;
    if (t < still) {
      carrier.parent = retargeter_.ancestor(t);
      carrier.rest_head = rotation::rotate(unturn, skeleton.bones[*skeleton.index(names[t])].head);
    }
    carriers_.push_back(carrier);
  }
  for (Carrier& carrier : carriers_)
    if (carrier.parent >= 0) {
      const Vec3& above = carriers_[static_cast<std::size_t>(carrier.parent)].rest_head;
      for (std::size_t i = 0; i < 3; ++i) carrier.from_parent[i] = carrier.rest_head[i] - above[i];
    }
  std::vector<bool> placed(carriers_.size(), false);
  while (order_.size() < carriers_.size())
    for (std::size_t c = 0; c < carriers_.size(); ++c)
      if (!placed[c] &&
          (carriers_[c].parent < 0 || placed[static_cast<std::size_t>(carriers_[c].parent)])) {
        placed[c] = true;
        order_.push_back(c);
      }

  // The root-motion bone.
  const motion::RootMotionBones& roots = map.root_motion;
  if (roots.bone.empty())
    throw InputError(source, "the bone map \"" + map.name +
                                 "\" names no root-motion bone (root_motion.bone, or a bone "
                                 "for the hips channels): there is nothing to move the body with");
  const auto root = skeleton.index(roots.bone);
  if (!root)
    throw InputError(source, "the root-motion bone \"" + roots.bone + "\" is not in the skeleton");
  root_name_ = roots.bone;
  root_rest_ = rotation::multiply(
      unturn, motion::rest_orientation(skeleton.bones[*root].rotation, roots.bone, source));
  if (const int parent = skeleton.bones[*root].parent;
      parent >= 0 && carrier_of[static_cast<std::size_t>(parent)] != still)
    root_parent_carrier_ = static_cast<int>(carrier_of[static_cast<std::size_t>(parent)]);

  // The soles: each bone in the skeleton, below the root, following its leg.
  std::map<std::size_t, std::pair<Part, std::size_t>> sole_of_bone;  // bone -> (side, carrier)
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& sole = side == 0 ? roots.left_foot : roots.right_foot;
    const std::string which = kSideNames[side];
    if (sole.empty())
      throw InputError(source, "the bone map \"" + map.name + "\" names no " + which +
                                   " foot bones (root_motion." + which + "_foot, or a bone for " +
                                   std::string(motion::kDancerFeet[side]) +
                                   "'s channel): grounding needs the soles of both feet");
    const std::string leg_side = side == 0 ? ".L" : ".R";
    for (const motion::SoleBone& entry : sole) {
      const auto bone = skeleton.index(entry.bone);
      if (!bone)
        throw InputError(
            source, "the " + which + " sole bone \"" + entry.bone + "\" is not in the skeleton");
      std::size_t moved_by = *bone;
      if (!entry.follows.empty()) {
        const auto follows = skeleton.index(entry.follows);
        if (!follows)
          throw InputError(source, "the " + which + " sole bone \"" + entry.bone + "\" follows \"" +
                                       entry.follows + "\", which is not in the skeleton");
        moved_by = *follows;
      }
      if (!is_at_or_below(skeleton, moved_by, *root))
        throw InputError(source, "the " + which + " sole bone \"" + entry.bone +
                                     "\" is not below the root-motion bone \"" + roots.bone +
                                     "\": moving the root would leave the foot behind");
      const std::size_t carrier = carrier_of[moved_by];
      const std::string dancer = carrier == still ? std::string() : dances_[carrier];
      const bool on_leg = dancer == "foot" + leg_side || dancer == "shin" + leg_side ||
                          dancer == "thigh" + leg_side;
      if (!on_leg)
        throw InputError(source,
                         "the " + which + " sole bone \"" + entry.bone + "\" does not follow the " +
                             which + " leg: " +
                             (carrier == still ? std::string("no bone the map drives is above it")
                                               : "it moves with \"" + names[carrier] +
                                                     "\", which dances the dancer's " + dancer) +
                             " (a bone that a constraint moves can name what it follows: "
                             "{\"bone\": ..., \"follows\": ...})");
      sole_of_bone[*bone] = {static_cast<Part>(side), carrier};
    }
  }

  // The points: as given (a mesh), or the ends of the sole bones and of the driven bones.
  if (points.empty()) {
    for (const auto& [bone, sole] : sole_of_bone) {
      points.push_back({bone, skeleton.bones[bone].head});
      points.push_back({bone, skeleton.bones[bone].tail});
    }
    for (const std::string& name : names) {
      const std::size_t bone = *skeleton.index(name);
      // A driven control above the root (a "master" turning the whole rig) is
      // no part of the body that could touch the floor.
      if (sole_of_bone.count(bone) || !is_at_or_below(skeleton, bone, *root)) continue;
      points.push_back({bone, skeleton.bones[bone].head});
      points.push_back({bone, skeleton.bones[bone].tail});
    }
  }
  point_count_ = points.size();
  std::map<std::pair<int, std::size_t>, std::size_t> group_of;  // (part, carrier) -> group
  std::vector<bool> checked(skeleton.bones.size(), false);
  double lowest_sole = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const BodyPoint& point = points[i];
    if (point.bone >= skeleton.bones.size())
      throw InputError(source, "point " + std::to_string(i) + " is on bone " +
                                   std::to_string(point.bone) +
                                   ", which the skeleton does not have");
    for (const double value : point.rest)
      if (!std::isfinite(value))
        throw InputError(source, "point " + std::to_string(i) + " is not finite");
    if (!checked[point.bone]) {
      checked[point.bone] = true;
      if (!is_at_or_below(skeleton, point.bone, *root) && !sole_of_bone.count(point.bone))
        throw InputError(source, "bone \"" + skeleton.bones[point.bone].name +
                                     "\" carries points of the body but is not below the "
                                     "root-motion bone \"" +
                                     roots.bone + "\"");
    }
    Part part = Part::other;
    std::size_t carrier = carrier_of[point.bone];
    if (const auto sole = sole_of_bone.find(point.bone); sole != sole_of_bone.end()) {
      part = sole->second.first;
      carrier = sole->second.second;
      lowest_sole = std::min(lowest_sole, point.rest[2]);
    }
    const auto key = std::pair{static_cast<int>(part), carrier};
    auto found = group_of.find(key);
    if (found == group_of.end()) {
      found = group_of.emplace(key, groups_.size()).first;
      groups_.push_back(Group{part, carrier, {}, {}, {}, {}, {}, 0.0});
    }
    Group& group = groups_[found->second];
    const Vec3 at = rotation::rotate(unturn, point.rest);
    const Vec3& head = carriers_[carrier].rest_head;
    group.x.push_back(at[0] - head[0]);
    group.y.push_back(at[1] - head[1]);
    group.z.push_back(at[2] - head[2]);
    group.original.push_back(i);
  }
  for (std::size_t side = 0; side < 2; ++side)
    if (std::none_of(groups_.begin(), groups_.end(),
                     [&](const Group& g) { return g.part == static_cast<Part>(side); }))
      throw InputError(source, "no point of the body is on the " + std::string(kSideNames[side]) +
                                   " sole bones");
  floor_ = floor ? *floor : lowest_sole;
  if (!std::isfinite(floor_)) throw InputError(source, "the floor height is not finite");

  // A sphere around each group (centre: the middle of its bounding box), and
  // the order: soles first, then the rest from the lowest at rest up.
  std::vector<double> lowest_at_rest;
  for (Group& group : groups_) {
    Vec3 low{}, high{};
    for (std::size_t d = 0; d < 3; ++d) {
      const auto& values = d == 0 ? group.x : d == 1 ? group.y : group.z;
      low[d] = *std::min_element(values.begin(), values.end());
      high[d] = *std::max_element(values.begin(), values.end());
      group.centre[d] = 0.5 * (low[d] + high[d]);
    }
    for (std::size_t i = 0; i < group.x.size(); ++i)
      group.radius = std::max(group.radius,
                              std::hypot(group.x[i] - group.centre[0], group.y[i] - group.centre[1],
                                         group.z[i] - group.centre[2]));
    group.radius *= 1.0 + 1e-12;
  }
  std::stable_sort(groups_.begin(), groups_.end(), [&](const Group& a, const Group& b) {
    if (a.part != b.part) return a.part < b.part;
    const double za = carriers_[a.carrier].rest_head[2] + a.centre[2] - a.radius;
    const double zb = carriers_[b.carrier].rest_head[2] + b.centre[2] - b.radius;
    return za < zb;
  });
}

void Body::pose(const double* frame_degrees, Pose& pose) const {
  const std::size_t driven = carriers_.size() - 1;
  pose.turns.resize(carriers_.size());
  pose.matrices.resize(carriers_.size());
  pose.heads.resize(carriers_.size());
  retargeter_.world_turns(std::span<const double>(frame_degrees, motion::kChannelCount),
                          std::span<Quaternion>(pose.turns.data(), driven), pose.scratch);
  place(pose);
}

void Body::pose_from(const double* frame_degrees, std::size_t from_bone,
                     std::span<const motion::Quaternion> dancer_turns, Pose& pose) const {
  const std::size_t driven = carriers_.size() - 1;
  pose.turns.resize(carriers_.size());
  pose.matrices.resize(carriers_.size());
  pose.heads.resize(carriers_.size());
  retargeter_.world_turns_from(std::span<const double>(frame_degrees, motion::kChannelCount),
                               from_bone, dancer_turns,
                               std::span<Quaternion>(pose.turns.data(), driven), pose.scratch);
  place(pose);
}

void Body::place(Pose& pose) const {
  const std::size_t driven = carriers_.size() - 1;
  pose.turns[driven] = {1.0, 0.0, 0.0, 0.0};
  for (std::size_t c = 0; c < carriers_.size(); ++c)
    pose.matrices[c] = rotation::to_matrix(pose.turns[c]);
  for (const std::size_t c : order_) {
    const Carrier& carrier = carriers_[c];
    if (carrier.parent < 0) {
      pose.heads[c] = carrier.rest_head;
      continue;
    }
    const auto p = static_cast<std::size_t>(carrier.parent);
    const auto& m = pose.matrices[p];
    const Vec3& d = carrier.from_parent;
    const Vec3& above = pose.heads[p];
    pose.heads[c] = {above[0] + m[0] * d[0] + m[1] * d[1] + m[2] * d[2],
                     above[1] + m[3] * d[0] + m[4] * d[1] + m[5] * d[2],
                     above[2] + m[6] * d[0] + m[7] * d[1] + m[8] * d[2]};
  }
}

void Body::world_points(const Pose& pose, const Vec3& translation, std::span<double> out) const {
  if (out.size() != 3 * point_count_)
    throw std::invalid_argument("world_points: out must hold 3 values per point");
  const Quaternion turn = rotation::axis_angle(2, facing_);
  for (const Group& group : groups_) {
    const auto& m = pose.matrices[group.carrier];
    const Vec3& head = pose.heads[group.carrier];
    for (std::size_t i = 0; i < group.x.size(); ++i) {
      const double x = group.x[i], y = group.y[i], z = group.z[i];
      const Vec3 local{head[0] + m[0] * x + m[1] * y + m[2] * z,
                       head[1] + m[3] * x + m[4] * y + m[5] * z,
                       head[2] + m[6] * x + m[7] * y + m[8] * z};
      const Vec3 world = rotation::rotate(turn, local);
      double* slot = out.data() + 3 * group.original[i];
      for (std::size_t d = 0; d < 3; ++d) slot[d] = world[d] + translation[d];
    }
  }
}

std::optional<std::size_t> Body::carrier_dancing(std::string_view dancer_bone) const {
  const auto found = std::find(dances_.begin(), dances_.end(), dancer_bone);
  if (found == dances_.end()) return std::nullopt;
  return static_cast<std::size_t>(found - dances_.begin());
}

bool Body::same_bones(const Body& other) const noexcept {
  if (!turns_dancer_like(other) || carriers_.size() != other.carriers_.size()) return false;
  for (std::size_t c = 0; c < carriers_.size(); ++c)
    if (carriers_[c].parent != other.carriers_[c].parent ||
        carriers_[c].rest_head != other.carriers_[c].rest_head)
      return false;
  return true;
}

}  // namespace dancevo::grounding
