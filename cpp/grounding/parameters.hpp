#pragma once
// The constants of the grounding (GROUNDING.md has the method and the reasons
// for each value). Lengths in metres, times in seconds: the same physical
// motion at every frame rate.
#include <optional>
#include <string>

#include "grounding/envelope.hpp"

namespace dancevo::grounding {

struct GroundingParameters {
  // A foot (or another part of the body) is a candidate for carrying the
  // weight while its lowest point is within this of the body's lowest point.
  double contact_band = 0.02;
  // The points of a foot within this of the foot's lowest point form its
  // contact patch, weighted linearly from 1 at the lowest to 0 at this height.
  double patch_height = 0.01;
  // The other foot takes the weight once its lowest point is this much lower
  // than the supporting foot's: the support does not flicker between two feet
  // standing level.
  double takeover_margin = 0.005;
  // The weight moves from one foot to the other over this long.
  double handover_seconds = 0.1;
  // The root's acceleration never exceeds these (m/s^2): downward, 1.4 g (the
  // hips pulled down by the bending legs, so that after a stamp they come down
  // on time instead of hanging in the air); upward, about gravity (a harder
  // push overshoots and hangs coming down). GROUNDING.md, "Up and down". At
  // 30 fps the vertical velocity then changes by at most 0.45 m/s down and
  // 0.3 up from one frame to the next, under issue 12's 0.5; with planted
  // feet the hips do not move across the floor (without them, 0.28 + 0.017
  // m/s more across it).
  double max_fall_acceleration = 13.5;
  double max_push_acceleration = 9.0;
  double max_horizontal_acceleration = 8.5;
  // Without planted feet, the root follows the supporting foot across the
  // floor, and is pulled home: not within `lane_radius` of the dancer's own
  // spot; beyond it, back at (distance - lane_radius) / pull_seconds, at most
  // max_pull_speed, changing by at most pull_acceleration.
  double lane_radius = 0.15;
  double pull_seconds = 4.0;
  double max_pull_speed = 0.04;
  double pull_acceleration = 0.5;
  // Planted feet: while a foot is on the floor (within contact_band of the
  // lowest point, for at least shortest_stance_seconds), its leg holds it
  // where it landed, the hips staying above their spot; the hold comes in
  // over plant_in_seconds and lets go over plant_out_seconds after the foot
  // leaves. Off: the dance's own legs, the root following the supporting foot.
  // (Let go of over 0.12 s, a foot going back to a danced leg far from its
  // plant snapped more: GROUNDING.md, "Snapping feet".)
  bool plant_feet = true;
  double shortest_stance_seconds = 0.1;
  double plant_in_seconds = 0.05;
  double plant_out_seconds = 0.25;
  // The hips stay low enough that a held leg reaches its plant at this share
  // of its full length (a little bend left at the knee).
  double planted_reach = 0.995;
  // The hips come down at most this far below their danced height for a held
  // leg to reach its plant; a plant that needs more is let go of (the foot
  // steps anew).
  double deepest_crouch = 0.15;
  // Where the hips cannot come down as fast as the body's lowest point rises,
  // a foot reaches down to this height above the floor (within the figures'
  // 2 cm).
  double touch_gap = 0.015;
  // How many times the feet reach down, the height found again after each
  // (GROUNDING.md, "Reaching down": each round puts more frames on the floor,
  // fewer each time: four gave 95-99% of frames, six half a point more).
  int touch_rounds = 4;
  // A foot not held stays this far above the floor while the other foot
  // carries the weight (its leg bends it out; on the floor when neither is
  // held): clear of the contact figures' 2 cm, so that it neither scuffs the
  // floor nor counts as a sliding contact.
  double swing_clearance = 0.03;
  // A leg's planting correction (its planted angles less its danced ones)
  // that goes flip_degrees away (in some angle) for at most flip_seconds and
  // comes back to within flip_return_degrees of where it was is the leg
  // solve flipping between two turns of the thigh (where none is within its
  // limits), not a move of the dance: it is bridged, the correction eased
  // across those frames (GROUNDING.md, "Flips bridged"). 0 s: none are.
  double flip_seconds = 0.13;
  double flip_degrees = 30.0;
  double flip_return_degrees = 20.0;

  friend bool operator==(const GroundingParameters&, const GroundingParameters&) = default;
};

// The root's vertical bounds per frame squared at `fps` (bounded_bend_above's).
Bend vertical_bend(const GroundingParameters& parameters, double fps);

// Why the parameters are unusable ("contact_band must be > 0"), or nullopt.
std::optional<std::string> find_grounding_problem(const GroundingParameters& parameters);

}  // namespace dancevo::grounding
