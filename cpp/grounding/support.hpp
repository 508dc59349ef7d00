#pragma once
// Which part of the body carries the weight at every frame, and so where the
// root must go across the floor for it to stay put (GROUNDING.md, "Support").
#include <cstdint>
#include <vector>

#include "grounding/contacts.hpp"
#include "grounding/parameters.hpp"

namespace dancevo::grounding {

struct Support {
  // Per frame, the part that has the weight (0 left foot, 1 right foot, 2 the
  // rest of the body: a knee, a hip), after any hand-over in progress ends.
  std::vector<std::uint8_t> part;
  // Per frame, x then y: the root's move from the previous frame that keeps
  // the weighted contact patch where it was (metres; 0 at frame 0).
  std::vector<double> wanted_move;
};

// The support is a foot within contact_band of the body's lowest point: the
// lower one by takeover_margin; of two feet level within that margin, the one
// that stays within the band longer (the dance is known ahead, so a foot about
// to lift gives the weight away before it moves), and the one before on a tie.
// The rest of the body takes the weight only when neither foot is within the
// band. A change of support blends the patches' moves over handover_seconds.
Support find_support(const Contacts& contacts, double fps, const GroundingParameters& parameters);

// The root's path across the floor (per frame, x then y, metres from its own
// spot): the wanted moves with their changes bounded by
// max_horizontal_acceleration, plus the pull home (GROUNDING.md, "Across the
// floor").
std::vector<double> path_across(const std::vector<double>& wanted_move, double fps,
                                const GroundingParameters& parameters);

}  // namespace dancevo::grounding
