#pragma once
// Planted feet (GROUNDING.md, "Planted feet"): while a foot is on the floor,
// its leg's angles are changed so that the foot stays where it landed, the
// hips above their own spot; off the floor the leg dances as danced. Done in
// the dancer's own space (the channel map's legs), so the five dancers and
// every rig a dance is baked onto get the same corrected dance.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "grounding/body.hpp"
#include "grounding/contacts.hpp"
#include "grounding/parameters.hpp"
#include "motion/channel_map.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

class LegPlanter {
 public:
  // InputError("<channel map>", ...) when `body` lacks a leg of humanoid-34
  // (thigh, shin and foot bones with their pitch channels, the thigh's heading
  // and roll). `seen` is the body the plantings will ground: when its bones
  // are not the dancer's (a rig's), the planter's legs have its lengths, the
  // feet staying the dancer's (GROUNDING.md, "A rig's own legs").
  LegPlanter(const motion::ChannelMap& body, const Body& seen);

  // What the planting reads of a pose's legs (the hips' turn, the thighs'
  // and feet's, the hip joints and ankles), once per frame.
  struct LegFrame {
    motion::Quaternion hips{};
    std::array<motion::Quaternion, 2> thigh{}, foot{};
    std::array<Vec3, 2> hip{}, ankle{};
  };

  struct Planted {
    std::vector<double> degrees;  // frames x 34, the legs planted
    // The legs of the danced dance (both passes of plant() plant them).
    std::vector<LegFrame> danced;
    // The danced turns of the dancer's own bones before the legs (frames x
    // those bones, the start of a pose's scratch.dancer_world): the planted
    // dance differs from the danced one only in the legs, so it is posed from
    // these (contacts()).
    std::vector<motion::Quaternion> danced_turns;
    // The legs of `degrees` as planted_contacts() last posed them (empty
    // when it posed a body whose bones are not the planter's).
    std::vector<LegFrame> legs;
    // The dance `legs` and `posed_contacts` are of (frames x 34), and the
    // body those contacts were found on (compared, never read through: it
    // is null when nothing is kept). Each step of the planting changes the
    // dance a stretch at a time, so only the frames whose angles changed
    // since are posed again (planted_contacts).
    std::vector<double> posed;
    Contacts posed_contacts;
    const Body* posed_on = nullptr;
    // How firmly each foot (0 left, 1 right) is held at each frame, 0 to 1,
    // by the last pass of the planting (a foot held less than half swings).
    std::array<std::vector<double>, 2> held;
  };
  // degrees: frames x 34 at `fps`; the dance with the legs planted, for hips
  // that stay above their spot across the floor (only their height moves),
  // into `planted` (its buffers reused: every field is written anew).
  // `seen` is the body being grounded: its points are the ones planted on the
  // floor when its bones are the planter's (Body::same_bones), else the
  // planter's own bone ends are.
  void plant(const Body& seen, std::span<const double> degrees, double fps,
             const GroundingParameters& parameters, Planted& planted) const;

  // find_contacts(body, degrees, ...) of a dance that differs from the danced
  // one of `planted` only in the legs' channels: only the legs are posed
  // again, when `body` turns the dancer's bones like the planter's own body
  // (the dancers' body mesh does); else every bone is.
  Contacts contacts(const Body& body, std::span<const double> degrees, const Planted& planted,
                    const GroundingParameters& parameters, bool shifts,
                    const PoseVisitor& visit = {}) const;

  // contacts(body, planted.degrees, planted, ...) without the moves, keeping
  // the legs it poses in planted.legs when `body`'s bones are the planter's
  // (touch_down reads them instead of posing the dance again). Then only the
  // frames whose angles differ from planted.posed are posed, when
  // planted.posed_contacts were found on `body`: the same to the bit.
  // Returns planted.posed_contacts, refreshed.
  const Contacts& planted_contacts(const Body& body, Planted& planted,
                                   const GroundingParameters& parameters) const;

  // The last step of planted feet, once the root's height is known (`height`,
  // frames, for `seen` as plant() took it): wherever the body's lowest point
  // would hang more than touch_gap above the floor, one foot (the lower one
  // over that stretch) reaches down to touch_gap above it, so that it stays
  // on the floor where the hips could not follow. Changes planted.degrees.
  // `seen_contacts` are planted_contacts(seen, planted, ...).
  void touch_down(const Body& seen, std::span<const double> height, double fps,
                  const GroundingParameters& parameters, const Contacts& seen_contacts,
                  Planted& planted) const;

  // Swinging feet lifted by the grounded body's own soles: a rig's were
  // lifted out of the floor by the dancer's proportions, and on the rig's own
  // legs one can still go through it, so that the hips would rise over it.
  // Where a swinging foot would be below the floor (plus the swing clearance)
  // with the hips at the height the rest of the body asks for, the ankle is
  // lifted by what it misses (GROUNDING.md, "Swinging feet on a rig"); on the
  // dancers' own points that is rare (the planting lifted them by those).
  // Changes planted.degrees; false when nothing was lifted. `seen_contacts`
  // are planted_contacts(seen, planted, ...).
  bool lift_swinging(const Body& seen, double fps, const GroundingParameters& parameters,
                     const Contacts& seen_contacts, Planted& planted) const;

  // Held feet held on the grounded body's own soles: a rig's were held on
  // the dancer's bone ends, so on its own legs its soles still move across
  // the floor (and a dancer's drift a little). Over each run of frames a foot
  // is held (at least half), its sole patch's move since the run began (read
  // on `seen`) is taken off the ankle across the floor, where the sole keeps
  // its height (GROUNDING.md, "Held feet on a rig"). Changes
  // planted.degrees; false when nothing moved.
  bool hold_on_soles(const Body& seen, const GroundingParameters& parameters,
                     Planted& planted) const;

  // The leg solve's flips bridged (GROUNDING.md, "Flips bridged"): where a
  // leg's correction (planted.degrees less `danced`, its five angles) goes
  // parameters.flip_degrees away for at most flip_seconds and comes back to
  // within flip_return_degrees, the correction over those frames is eased
  // from the frame before to the frame after (the angles kept within their
  // limits). The dance's own moves are its danced angles, left as they are.
  // Changes planted.degrees; returns how many leg frames were bridged.
  std::size_t bridge_flips(std::span<const double> danced, double fps,
                           const GroundingParameters& parameters, Planted& planted) const;

 private:
  // The planter's own skeleton: the dancer's, with the hip, knee and ankle
  // joints of `seen` when its bones are not the dancer's.
  static RestSkeleton skeleton_for(const motion::ChannelMap& body, const Body& seen);
  LegPlanter(const motion::ChannelMap& body, const RestSkeleton& skeleton);

  LegFrame leg_frame(const Body::Pose& pose) const;

  // The points of each foot that can touch the floor, as offsets from the
  // foot bone's rest head (its sole points carried by the foot bone).
  struct Soles {
    // (x, y and z apart, so that the heights vectorise.)
    std::array<std::vector<double>, 2> x, y, z;
    void add(std::size_t side, const Vec3& offset) {
      x[side].push_back(offset[0]), y[side].push_back(offset[1]), z[side].push_back(offset[2]);
    }
    // The lowest of them below the ankle when the foot is turned by `foot`.
    double lowest(std::size_t side, const motion::Quaternion& foot) const;
    // The heights below the ankle for the foot's turn `m` (a matrix), into
    // `kept` with kKeep, and their lowest.
    template <bool kKeep>
    double heights(std::size_t side, const std::array<double, 9>& m, double* kept) const;
    // The same lowest, and where the foot then meets the floor across it
    // from the ankle (x, y): its points within `patch` of the lowest,
    // weighted from 1 at the lowest to 0 at `patch` above it (as the contacts
    // weigh them).
    struct Contact {
      double lowest = 0.0;
      std::array<double, 2> across{};
    };
    Contact contact(std::size_t side, const motion::Quaternion& foot, double patch) const;
  };
  Soles soles_of(const Body& body) const;

  // One pass: the stances and the hips' height found on `seen` (the contacts
  // of a dance), the legs of `degrees` (posed in `frames`) planted by them.
  // `sole_rounds`: how many times a held ankle is moved to put its sole back
  // (0: held by its ankle, sent up or down by its sole's miss).
  // `out` gets the planted dance (its room kept from an earlier pass), `held`
  // how firmly each foot is held at each frame.
  void plant_once(std::span<const double> degrees, const std::vector<LegFrame>& frames,
                  const Contacts& seen, double floor, const Soles& soles, double fps,
                  const GroundingParameters& parameters, int sole_rounds, std::vector<double>& out,
                  std::array<std::vector<double>, 2>& held) const;

  // The legs of planted.degrees in planted.legs: kept by planted_contacts on
  // the grounded body's own points when its bones are the planter's (true),
  // else posed here on the planter's own bones (false).
  bool legs_at_hand(const Body& seen, const GroundingParameters& parameters,
                    Planted& planted) const;

  struct Leg;
  // A leg's five angles (channel, degrees: thigh pitch, heading, roll, knee,
  // ankle), each within its channel's limits.
  using LegAngles = std::array<std::pair<std::size_t, double>, 5>;
  struct LegPose {
    LegAngles angles{};
    Vec3 ankle{};                // where they put the ankle
    motion::Quaternion foot{};   // and the foot's turn from rest
    motion::Quaternion thigh{};  // and the thigh's
  };
  // The leg solve and what it stands on (leg_solve.cpp).
  // The ankle, foot and thigh of pose.angles, the hips turned by `hips`, the
  // hip joint at `hip`.
  void pose_leg(const Leg& leg, const motion::Quaternion& hips, const Vec3& hip,
                LegPose& pose) const;
  // Whether the thigh's turn `local` (relative to the hips, in its rest
  // axes) has every Euler angle within its limits.
  bool thigh_within(const Leg& leg, const motion::Quaternion& local) const;
  // How far the thigh's turn `local` goes past its limits, summed over its
  // Euler angles (radians, or near them: sines and pseudo-angles where the
  // limits allow thigh_within's fast comparison); 0 within them.
  double thigh_excess(const Leg& leg, const motion::Quaternion& local) const;
  // The same two read off the sides of the turn (rotation::euler_sides),
  // where the limits allow the fast comparison (Leg::fast_limits).
  bool sides_within(const Leg& leg, const motion::rotation::EulerSides& sides) const;
  double sides_excess(const Leg& leg, const motion::rotation::EulerSides& sides) const;
  // The angles that put the leg's ankle at `ankle` with its foot along
  // `pointing`, the hip joint at `hip`, from the danced thigh turn `thigh`
  // (hips turned by `hips`, the danced angles `row`); false when the ankle is
  // at the hip (GROUNDING.md, "The leg solve"). A zero `pointing` keeps no
  // direction: the thigh turns the least that takes the ankle there, the
  // foot keeping its angle of `row`.
  bool solve(const Leg& leg, const motion::Quaternion& thigh, const motion::Quaternion& hips,
             const double* row, const Vec3& hip, const Vec3& ankle, const Vec3& pointing,
             LegPose& out) const;

  // The leg solved (from the thigh turn `thigh`, as solve) with its ankle
  // sent up from `ankle` by `lift` until its lowest sole point clears `clear`:
  // up to three solves, each sent higher by what the last missed; `pose` gets
  // the last solve kept, false when none was. With `refuse_slow`, a solve that
  // does not halve the miss is not kept and ends the rounds (GROUNDING.md,
  // "Easing in and out").
  bool lift_clear(const Leg& leg, std::size_t side, const motion::Quaternion& thigh,
                  const motion::Quaternion& hips, const double* row, const Vec3& hip,
                  const Vec3& ankle, const Vec3& pointing, const Soles& soles, double clear,
                  double lift, bool refuse_slow, LegPose& pose) const;

  // The leg solved with its ankle at `at` (hip, thighs and feet of `frame`,
  // the danced angles `row`), then the ankle sent further up or down until its
  // sole, at height `sole` before, has moved `by` (up > 0), to a millimetre in
  // four solves at most; `pose` is the solve that came nearest. How far the
  // sole moved there, or nullopt when the leg could not be solved.
  std::optional<double> move_sole(const Leg& leg, const LegFrame& frame, std::size_t side,
                                  const double* row, Vec3 at, const Vec3& pointing, double sole,
                                  double by, const Soles& soles, LegPose& pose) const;

  struct Leg {
    std::size_t thigh = 0, shin = 0, foot = 0;  // carriers of body_ (the map's target bones)
    std::size_t hips = 0;
    std::size_t thigh_pitch = 0, thigh_heading = 0, thigh_roll = 0, shin_pitch = 0, foot_pitch = 0;
    // Those five channels, in LegAngles' order.
    std::array<std::size_t, 5> channels() const {
      return {thigh_pitch, thigh_heading, thigh_roll, shin_pitch, foot_pitch};
    }
    motion::Quaternion thigh_rest{}, shin_rest{}, foot_rest{};
    Vec3 thigh_to_shin{}, shin_to_foot{}, foot_along{};  // rest offsets, metres
    double thigh_length = 0.0, shin_length = 0.0;
    // How far from the hip joint a held or reaching foot's ankle may be: the
    // planted_reach share of the leg (a little bend left at the knee).
    double reach(const GroundingParameters& p) const {
      return p.planted_reach * (thigh_length + shin_length);
    }
    // The thigh's limits by Euler axis (radians), and as thigh_within
    // compares them (the middle axis's sines, the outer ones' tangents;
    // fast_limits: every outer limit within 90 degrees, else the angles are
    // found and compared).
    std::array<double, 3> low{}, high{}, low_tangent{}, high_tangent{};
    double low_sine = 0.0, high_sine = 0.0;
    // The outer axes' limits' sines (thigh_excess's pseudo-angles).
    std::array<double, 3> low_outer_sine{}, high_outer_sine{};
    bool fast_limits = true;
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
