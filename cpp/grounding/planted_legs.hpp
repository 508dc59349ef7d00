#pragma once
// Planted feet (GROUNDING.md, "Planted feet"): while a foot is on the floor,
// its leg's angles are changed so that the foot stays where it landed, the
// hips above their own spot; off the floor the leg dances as danced. Done in
// the dancer's own space (the channel map's legs), so the five dancers and
// every rig a dance is baked onto get the same corrected dance.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "grounding/body.hpp"
#include "grounding/contacts.hpp"
#include "grounding/parameters.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::grounding {

class LegPlanter {
 public:
  // InputError("<channel map>", ...) when `body` lacks a leg of humanoid-34
  // (thigh, shin and foot bones with their pitch channels, the thigh's heading
  // and roll).
  explicit LegPlanter(const motion::ChannelMap& body);

  struct Planted {
    std::vector<double> degrees;  // frames x 34, the legs planted
    // The danced turns of the dancer's own bones before the legs (frames x
    // those bones, the start of a pose's scratch.dancer_world): the planted
    // dance differs from the danced one only in the legs, so it is posed from
    // these (contacts()).
    std::vector<motion::Quaternion> danced_turns;
  };
  // degrees: frames x 34 at `fps`; returns the dance with the legs planted,
  // for hips that stay above their spot across the floor (only their height
  // moves).
  Planted plant(std::span<const double> degrees, double fps,
                const GroundingParameters& parameters) const;

  // find_contacts(body, degrees, ...) of a dance that differs from the danced
  // one of `planted` only in the legs' channels: only the legs are posed
  // again, when `body` turns the dancer's bones like the planter's own body
  // (the dancers' body mesh does); else every bone is.
  Contacts contacts(const Body& body, std::span<const double> degrees, const Planted& planted,
                    const GroundingParameters& parameters, bool shifts) const;

 private:
  // What the planting reads of the danced pose, posed once per frame.
  struct LegFrame {
    motion::Quaternion hips{};
    std::array<motion::Quaternion, 2> thigh{}, foot{};
    std::array<Vec3, 2> hip{}, ankle{};
  };
  LegFrame leg_frame(const Body::Pose& pose) const;

  // One pass: the stances and the hips' height found on `seen` (the contacts
  // of a dance), the legs of `degrees` (posed in `frames`) planted by them.
  std::vector<double> plant_once(std::span<const double> degrees,
                                 const std::vector<LegFrame>& frames, const Contacts& seen,
                                 double fps, const GroundingParameters& parameters) const;

  struct Leg {
    std::size_t thigh = 0, shin = 0, foot = 0;  // carriers of body_ (the map's target bones)
    std::size_t hips = 0;
    std::size_t thigh_pitch = 0, thigh_heading = 0, thigh_roll = 0, shin_pitch = 0, foot_pitch = 0;
    motion::Quaternion thigh_rest{}, shin_rest{}, foot_rest{};
    Vec3 thigh_to_shin{}, shin_to_foot{}, foot_along{};  // rest offsets, metres
    double thigh_length = 0.0, shin_length = 0.0;
    // Made once, not per frame: the foot's unit direction at rest, the shin's
    // and the foot's pitch axes (their rest X) in world axes.
    Vec3 foot_direction{}, shin_pitch_axis{}, foot_pitch_axis{};
  };
  const motion::ChannelMap& map_;
  Body body_;  // the dancer's rig, its bone ends as the points
  std::array<Leg, 2> legs_;
  std::array<std::size_t, 3> thigh_order_{};  // the channel map's Euler order (as axes)
  // The first dancer bone whose turn the planting changes (the bones are
  // listed parents first, so the legs' bones and all below them come after).
  std::size_t legs_from_ = 0;
};

}  // namespace dancevo::grounding
