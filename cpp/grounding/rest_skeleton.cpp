#include "grounding/rest_skeleton.hpp"

#include <cmath>
#include <set>

#include "common/errors.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

std::optional<std::size_t> RestSkeleton::index(std::string_view name) const noexcept {
  for (std::size_t b = 0; b < bones.size(); ++b)
    if (bones[b].name == name) return b;
  return std::nullopt;
}

void check_skeleton(const RestSkeleton& skeleton, const std::filesystem::path& source) {
  if (skeleton.bones.empty()) throw InputError(source, "the skeleton has no bones");
  if (!(std::isfinite(skeleton.scale) && skeleton.scale > 0.0))
    throw InputError(source,
                     "the armature's scale must be a positive number (a mirrored or "
                     "squashed armature cannot be grounded)");
  std::set<std::string_view> names;
  const auto count = static_cast<int>(skeleton.bones.size());
  for (const RestBone& bone : skeleton.bones) {
    if (bone.name.empty()) throw InputError(source, "a bone of the skeleton has no name");
    if (!names.insert(bone.name).second)
      throw InputError(source, "bone \"" + bone.name + "\" is listed twice");
    if (bone.parent < -1 || bone.parent >= count)
      throw InputError(source, "bone \"" + bone.name + "\": parent index " +
                                   std::to_string(bone.parent) + " is not a bone of the skeleton");
    for (const double value : bone.head)
      if (!std::isfinite(value))
        throw InputError(source, "bone \"" + bone.name + "\": head is not finite");
    for (const double value : bone.tail)
      if (!std::isfinite(value))
        throw InputError(source, "bone \"" + bone.name + "\": tail is not finite");
  }
  for (const RestBone& bone : skeleton.bones) {
    int at = bone.parent;
    for (int steps = 0; at >= 0; ++steps, at = skeleton.bones[static_cast<std::size_t>(at)].parent)
      if (steps > count)
        throw InputError(source, "bone \"" + bone.name + "\": its parents form a cycle");
  }
}

RestSkeleton dancer_skeleton(const motion::ChannelMap& body) {
  RestSkeleton skeleton;
  for (const motion::Bone& bone : body.bones) {
    RestBone rest;
    rest.name = bone.name;
    rest.parent = bone.parent.empty() ? -1 : static_cast<int>(*body.bone_index(bone.parent));
    rest.head = bone.head;
    rest.tail = bone.tail;
    rest.rotation = motion::rotation::to_matrix(motion::dancer_bone_rest(bone));
    skeleton.bones.push_back(std::move(rest));
  }
  return skeleton;
}

}  // namespace dancevo::grounding
