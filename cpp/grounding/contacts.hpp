#pragma once
// What touches the floor at every frame of a dance (GROUNDING.md, "Contacts"):
// the body posed frame by frame (before any root motion), its lowest point,
// each foot's lowest point and how its contact patch moves from one frame to
// the next. The expensive part of the grounding; the rest is sequences.
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "grounding/body.hpp"
#include "grounding/parameters.hpp"

namespace dancevo::grounding {

struct Contacts {
  std::size_t frames = 0;
  // Per frame: the lowest height of the whole body, and of each part (left
  // foot, right foot, the rest), +infinity for the rest when it is more than
  // contact_band above the lowest (then it was not looked at closely).
  std::vector<double> lowest;
  std::array<std::vector<double>, 3> part_lowest;
  // Per frame and part, x then y: how far the part's contact patch (its
  // points within patch_height of its lowest, weighted toward the lowest)
  // moved since the previous frame, in metres; 0 at frame 0 and for a part
  // not in contact. Empty when the moves were not asked for (no shifts).
  std::array<std::vector<double>, 3> shift;
  // Per frame, the turn (w, x, y, z) of the bone the root's location axes
  // hang from (Body::root_parent_carrier); empty when there is none.
  std::vector<double> root_parent_turn;
};

// Called with every frame's pose, in frame order.
using PoseVisitor = std::function<void(std::size_t frame, const Body::Pose& pose)>;
// Makes frame `frame`'s pose (frames in order).
using PoseMaker = std::function<void(std::size_t frame, Body::Pose& pose)>;

// degrees: frames x 34 (the dancer's pose-bone angles, row-major). Without
// `shifts` the patches' moves are left out (they cost most of the time, and
// only a root that follows the supporting foot needs them). `visit`, when
// given, sees each pose made: posing is most of the cost, so a caller that
// reads the same poses for something else does it here instead of posing the
// dance again.
Contacts find_contacts(const Body& body, std::span<const double> degrees,
                       const GroundingParameters& parameters, bool shifts = true,
                       const PoseVisitor& visit = {});
// The same for `frames` poses made by `make` (for a dance posed in part from
// another's turns, Body::pose_from).
Contacts find_contacts(const Body& body, std::size_t frames, const PoseMaker& make,
                       const GroundingParameters& parameters, bool shifts = true);

// Finds again, in `contacts` (found without the moves), the frames whose
// `redo` is set, posing each with `make`; the others are kept. A frame's
// lowest points depend on its pose alone, so the result is the same to the
// bit as finding every frame again, at the cost of the frames that changed
// (the grounding changes a dance a stretch at a time).
void refind_contacts(const Body& body, std::span<const unsigned char> redo, const PoseMaker& make,
                     const GroundingParameters& parameters, Contacts& contacts);

}  // namespace dancevo::grounding
