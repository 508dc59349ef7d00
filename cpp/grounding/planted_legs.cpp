#include "grounding/planted_legs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/errors.hpp"
#include "grounding/contacts.hpp"
#include "grounding/envelope.hpp"
#include "grounding/leg_geometry.hpp"
#include "grounding/pairs.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

namespace {

namespace rotation = motion::rotation;
using motion::Quaternion;
using namespace leg_geometry;

constexpr double kAtLimit = 1e-6;  // degrees
// How many times a held ankle is moved to put its sole back where it came down:
// two leave the sole within half a millimetre in most frames (a third round
// made the grounding 10% dearer for a few thousandths of a m/s of slide).
constexpr int kSoleHoldRounds = 2;
// Solves move_sole makes at most to bring a sole within a millimetre of where
// it is sent: with two steps of the ankle by the sole's miss, a foot reaching
// down missed by over a centimetre in a few frames (the limits turn its foot
// as the ankle goes), so the reach went through the floor and was refused,
// leaving the foot hanging for that frame alone (GROUNDING.md, "Reaching
// down": four, the secant and the best solve kept).
constexpr int kSoleMoveSolves = 4;
const char* const kSource = "<channel map>";

std::size_t channel(const motion::ChannelMap& body, const std::string& name) {
  const auto found = body.channel_index(name);
  if (!found) throw InputError(kSource, "planted feet need the channel \"" + name + "\"");
  return *found;
}

motion::BoneMap dancer_map(const motion::ChannelMap& body) {
  return motion::parse_bone_map(motion::bone_map_preset_json("dancer"), "dancer", body);
}

// Stance runs of one foot: frames where it is within the band of the body's
// lowest point, runs shorter than `shortest` dropped and gaps shorter than
// `gap` closed (a foot lifting for an instant keeps its plant).
std::vector<std::pair<std::size_t, std::size_t>> stances(const Contacts& c, std::size_t foot,
                                                         double band, std::size_t shortest,
                                                         std::size_t gap) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t f = 0; f < c.frames;) {
    if (c.part_lowest[foot][f] - c.lowest[f] > band) {
      ++f;
      continue;
    }
    std::size_t end = f;
    while (end + 1 < c.frames && c.part_lowest[foot][end + 1] - c.lowest[end + 1] <= band) ++end;
    if (!runs.empty() && f - runs.back().second <= gap)
      runs.back().second = end;
    else
      runs.emplace_back(f, end);
    f = end + 1;
  }
  std::erase_if(runs, [&](const auto& run) { return run.second - run.first + 1 < shortest; });
  return runs;
}

// The share of the swing clearance a swinging foot is lifted by while the
// other foot is held `other_held` (0 to 1): all of it once the other is held
// at least half, so that a step's swing clears the floor.
double swing_clearance_share(double other_held) { return std::clamp(2.0 * other_held, 0.0, 1.0); }

}  // namespace

RestSkeleton LegPlanter::skeleton_for(const motion::ChannelMap& body, const Body& seen) {
  RestSkeleton skeleton = dancer_skeleton(body);
  const Body own(body, dancer_map(body), skeleton, {}, std::nullopt, kSource, 0.0);
  if (own.same_bones(seen)) return skeleton;
  // Where the grounded body's joints are with every channel at 0 (the
  // dancer's rest: each bone turned by its rest's alignment alone), relative
  // to its hips: under the same dance its bones turn as the dancer's do, so
  // a leg solve on these lengths puts its own ankle where it is asked to.
  // (Its feet stay the dancer's: planted by a rig's own sole points instead,
  // a Mixamo-named rig's rolling toes slid more; its floor is its own feet's.)
  const std::vector<double> zero(motion::kChannelCount, 0.0);
  Body::Pose rest;
  seen.pose(zero.data(), rest);
  const auto hips = seen.carrier_dancing(motion::kDancerRootBone);
  const auto own_hips = skeleton.index(motion::kDancerRootBone);
  if (!hips || !own_hips) return skeleton;
  const Vec3 base = skeleton.bones[*own_hips].head;
  const auto moved_to = [&](std::size_t carrier) {
    return plus(base, minus(rest.heads[carrier], rest.heads[*hips]));
  };
  for (std::size_t side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? ".L" : ".R";
    const auto thigh = seen.carrier_dancing("thigh" + s), shin = seen.carrier_dancing("shin" + s),
               foot = seen.carrier_dancing("foot" + s);
    const auto own_thigh = skeleton.index("thigh" + s), own_shin = skeleton.index("shin" + s),
               own_foot = skeleton.index("foot" + s);
    if (!thigh || !shin || !foot || !own_thigh || !own_shin || !own_foot) continue;
    RestBone &t = skeleton.bones[*own_thigh], &k = skeleton.bones[*own_shin],
             &f = skeleton.bones[*own_foot];
    const Vec3 along = minus(f.tail, f.head);
    t.head = moved_to(*thigh), k.head = moved_to(*shin), f.head = moved_to(*foot);
    t.tail = k.head, k.tail = f.head, f.tail = plus(f.head, along);
  }
  return skeleton;
}

LegPlanter::LegPlanter(const motion::ChannelMap& body, const Body& seen)
    : LegPlanter(body, skeleton_for(body, seen)) {}

LegPlanter::LegPlanter(const motion::ChannelMap& body, const RestSkeleton& skeleton)
    : map_(body), body_(body, dancer_map(body), skeleton, {}, std::nullopt, kSource, 0.0) {
  const std::vector<std::string> carriers = dancer_map(body).target_bones();
  const auto carrier = [&](const std::string& name) {
    const auto found = std::find(carriers.begin(), carriers.end(), name);
    if (found == carriers.end())
      throw InputError(kSource, "planted feet need the bone \"" + name + "\"");
    return static_cast<std::size_t>(found - carriers.begin());
  };
  const auto bone = [&](const std::string& name) -> const motion::Bone& {
    return body.bones[*body.bone_index(name)];
  };
  for (std::size_t side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? ".L" : ".R";
    Leg& leg = legs_[side];
    leg.hips = carrier(std::string(motion::kDancerRootBone));
    leg.thigh = carrier("thigh" + s);
    leg.shin = carrier("shin" + s);
    leg.foot = carrier("foot" + s);
    leg.thigh_pitch = channel(body, "thigh" + s + ".pitch");
    leg.thigh_heading = channel(body, "thigh" + s + ".heading");
    leg.thigh_roll = channel(body, "thigh" + s + ".roll");
    leg.shin_pitch = channel(body, "shin" + s + ".pitch");
    leg.foot_pitch = channel(body, "foot" + s + ".pitch");
    leg.thigh_rest = motion::dancer_bone_rest(bone("thigh" + s));
    leg.shin_rest = motion::dancer_bone_rest(bone("shin" + s));
    leg.foot_rest = motion::dancer_bone_rest(bone("foot" + s));
    // The lengths are the planter's own skeleton's (a rig's legs, for a rig).
    const auto own = [&](const std::string& name) -> const RestBone& {
      return skeleton.bones[*skeleton.index(name)];
    };
    const RestBone &thigh = own("thigh" + s), &shin = own("shin" + s), &foot = own("foot" + s);
    leg.thigh_to_shin = minus(shin.head, thigh.head);
    leg.shin_to_foot = minus(foot.head, shin.head);
    leg.foot_along = minus(foot.tail, foot.head);
    leg.thigh_length = length(leg.thigh_to_shin);
    leg.shin_length = length(leg.shin_to_foot);
    leg.foot_direction = scaled(leg.foot_along, 1.0 / length(leg.foot_along));
    leg.shin_pitch_axis = rotation::rotate(leg.shin_rest, {1.0, 0.0, 0.0});
    leg.foot_pitch_axis = rotation::rotate(leg.foot_rest, {1.0, 0.0, 0.0});
  }
  legs_from_ = body.bones.size();
  for (const Leg& leg : legs_)
    for (const std::size_t c : leg.channels())
      legs_from_ = std::min(legs_from_, *body.bone_index(body.channels[c].bone));
  if (!rotation::parse_order(body.rotation_mode, thigh_order_))
    throw InputError(kSource, "the channel map's rotation mode \"" + body.rotation_mode +
                                  "\" is not an Euler order");
  // The thigh's limits by axis (its pitch is X, heading Y, roll Z), a
  // micro-degree wider (an angle clamped to a limit reads back a rounding
  // past it), and what thigh_within compares them as.
  constexpr double kRight = std::numbers::pi / 2.0;
  for (Leg& leg : legs_) {
    const std::size_t channels[] = {leg.thigh_pitch, leg.thigh_heading, leg.thigh_roll};
    leg.fast_limits = true;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      leg.low[axis] = (body.channels[channels[axis]].min_degrees - kAtLimit) / kDegrees;
      leg.high[axis] = (body.channels[channels[axis]].max_degrees + kAtLimit) / kDegrees;
      const bool middle = axis == thigh_order_[1];
      if (!middle && (leg.low[axis] <= -kRight || leg.high[axis] >= kRight))
        leg.fast_limits = false;
      leg.low_tangent[axis] = middle ? 0.0 : std::tan(leg.low[axis]);
      leg.high_tangent[axis] = middle ? 0.0 : std::tan(leg.high[axis]);
      leg.low_outer_sine[axis] = std::sin(leg.low[axis]);
      leg.high_outer_sine[axis] = std::sin(leg.high[axis]);
      if (middle) {
        leg.low_sine = std::sin(std::max(leg.low[axis], -kRight));
        leg.high_sine = std::sin(std::min(leg.high[axis], kRight));
      }
    }
  }
}

LegPlanter::LegFrame LegPlanter::leg_frame(const Body::Pose& pose) const {
  LegFrame frame;
  frame.hips = pose.turns[legs_[0].hips];
  for (std::size_t side = 0; side < 2; ++side) {
    frame.thigh[side] = pose.turns[legs_[side].thigh];
    frame.foot[side] = pose.turns[legs_[side].foot];
    frame.hip[side] = pose.heads[legs_[side].thigh];
    frame.ankle[side] = pose.heads[legs_[side].foot];
  }
  return frame;
}

void LegPlanter::plant(const Body& seen, std::span<const double> degrees, double fps,
                       const GroundingParameters& p, Planted& planted) const {
  // The plants and the floor are seen on the grounded body's own points (the
  // dancer's mesh) when its bones are the planter's, so that a held foot's
  // lowest point is where the grounding will find it; else on the bone ends.
  const Body& eye = body_.same_bones(seen) ? seen : body_;
  const Soles soles = soles_of(eye);
  // The danced dance is posed once: its contacts, the legs the solve reads and
  // the turns of the bones the planting leaves alone.
  const std::size_t frames = degrees.size() / motion::kChannelCount;
  const std::size_t bones = legs_from_;  // the turns the planting leaves alone
  planted.danced_turns.resize(frames * bones);
  std::vector<LegFrame>& danced = planted.danced;
  danced.resize(frames);
  planted.posed_contacts =
      find_contacts(eye, degrees, p, false, [&](std::size_t f, const Body::Pose& pose) {
        danced[f] = leg_frame(pose);
        std::copy_n(pose.scratch.dancer_world.begin(), bones,
                    planted.danced_turns.begin() + static_cast<std::ptrdiff_t>(f * bones));
      });
  // Twice: the second pass finds the stances on the first's planted dance,
  // where the feet that are held no longer dance under the floor. The
  // danced dance's contacts and legs are kept: the frames the first pass
  // leaves as danced are not posed again for the second, nor those the
  // second leaves as the first had them for the grounding's contacts. The
  // first pass holds its feet by the ankle alone (no sole rounds): only
  // where its feet stand is read, and that costs a tenth less
  // (GROUNDING.md, "The first pass by the ankle").
  plant_once(degrees, danced, planted.posed_contacts, eye.floor(), soles, fps, p, 0,
             planted.degrees, planted.held);
  planted.legs = danced;
  planted.posed.assign(degrees.begin(), degrees.end());
  planted.posed_on = &eye;
  // (The first pass's contacts, kept in planted.posed_contacts, which the
  // second pass reads as it writes planted.degrees anew.)
  const Contacts& first = planted_contacts(eye, planted, p);
  plant_once(degrees, danced, first, eye.floor(), soles, fps, p, kSoleHoldRounds, planted.degrees,
             planted.held);
}

LegPlanter::Soles LegPlanter::soles_of(const Body& body) const {
  Soles soles;
  for (const Body::Group& group : body.groups())
    for (std::size_t side = 0; side < 2; ++side)
      if (static_cast<std::size_t>(group.part) == side && group.carrier == legs_[side].foot)
        for (std::size_t i = 0; i < group.x.size(); ++i)
          soles.add(side, {group.x[i], group.y[i], group.z[i]});
  for (std::size_t side = 0; side < 2; ++side)
    if (soles.x[side].empty()) {
      soles.add(side, {0.0, 0.0, 0.0});
      soles.add(side, legs_[side].foot_along);
    }
  return soles;
}

double LegPlanter::Soles::lowest(std::size_t side, const Quaternion& foot) const {
  return heights<false>(side, rotation::to_matrix(foot), nullptr);
}

template <bool kKeep>
double LegPlanter::Soles::heights(std::size_t side, const std::array<double, 9>& m,
                                  double* kept) const {
  // Only the bottom row of the foot's turn matters for a height; two pairs of
  // heights at a time (pairs.hpp: the same lowest to the bit).
  const double mx = m[6], my = m[7], mz = m[8];
  const double *px = x[side].data(), *py = y[side].data(), *pz = z[side].data();
  const std::size_t n = x[side].size();
  const Pair vx{mx, mx}, vy{my, my}, vz{mz, mz};
  Pair low0{INFINITY, INFINITY}, low1 = low0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const Pair a = vx * load_pair(px + i) + vy * load_pair(py + i) + vz * load_pair(pz + i);
    const Pair b =
        vx * load_pair(px + i + 2) + vy * load_pair(py + i + 2) + vz * load_pair(pz + i + 2);
    if constexpr (kKeep) store_pair(kept + i, a), store_pair(kept + i + 2, b);
    low0 = lowest_of(a, low0);
    low1 = lowest_of(b, low1);
  }
  double low = std::min(std::min(low0[0], low0[1]), std::min(low1[0], low1[1]));
  for (; i < n; ++i) {
    const double height = mx * px[i] + my * py[i] + mz * pz[i];
    if constexpr (kKeep) kept[i] = height;
    low = std::min(low, height);
  }
  return low;
}

LegPlanter::Soles::Contact LegPlanter::Soles::contact(std::size_t side, const Quaternion& foot,
                                                      double patch) const {
  const auto m = rotation::to_matrix(foot);
  const double *px = x[side].data(), *py = y[side].data(), *pz = z[side].data();
  const std::size_t n = x[side].size();
  const auto height_of = [&](std::size_t i) { return m[6] * px[i] + m[7] * py[i] + m[8] * pz[i]; };
  // Each point's height found once, for the lowest and for the patch (a
  // foot of the dancers' mesh has some 130 points; a bigger one is read twice).
  constexpr std::size_t kKept = 512;
  std::array<double, kKept> kept;
  const bool keep = n <= kKept;
  const double low = keep ? heights<true>(side, m, kept.data()) : heights<false>(side, m, nullptr);
  double wx = 0.0, wy = 0.0, total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double height = (keep ? kept[i] : height_of(i)) - low;
    if (height >= patch) continue;
    const double w = 1.0 - height / patch;
    wx += w * (m[0] * px[i] + m[1] * py[i] + m[2] * pz[i]);
    wy += w * (m[3] * px[i] + m[4] * py[i] + m[5] * pz[i]);
    total += w;
  }
  return {low, {wx / total, wy / total}};
}

Contacts LegPlanter::contacts(const Body& body, std::span<const double> degrees,
                              const Planted& planted, const GroundingParameters& p, bool shifts,
                              const PoseVisitor& visit) const {
  if (!body.turns_dancer_like(body_)) return find_contacts(body, degrees, p, shifts, visit);
  const std::size_t bones = legs_from_;
  const auto make = [&](std::size_t f, Body::Pose& pose) {
    body.pose_from(degrees.data() + f * motion::kChannelCount, legs_from_,
                   std::span(planted.danced_turns).subspan(f * bones, bones), pose);
    if (visit) visit(f, pose);
  };
  return find_contacts(body, degrees.size() / motion::kChannelCount, make, p, shifts);
}

const Contacts& LegPlanter::planted_contacts(const Body& body, Planted& planted,
                                             const GroundingParameters& p) const {
  if (!body_.same_bones(body)) {
    planted.legs.clear();
    planted.posed_on = nullptr;
    planted.posed_contacts = contacts(body, planted.degrees, planted, p, false);
    return planted.posed_contacts;
  }
  const std::size_t frames = planted.degrees.size() / motion::kChannelCount;
  const auto keep_legs = [&](std::size_t f, const Body::Pose& pose) {
    planted.legs[f] = leg_frame(pose);
  };
  if (planted.posed_on != &body || planted.posed.size() != planted.degrees.size() ||
      planted.legs.size() != frames) {
    planted.legs.resize(frames);
    planted.posed_contacts = contacts(body, planted.degrees, planted, p, false, keep_legs);
  } else {
    // A frame's pose depends on its own angles alone (and the danced turns
    // of the bones above the legs, which do not change): only the frames
    // whose angles differ, bit for bit, are posed again.
    std::vector<unsigned char> redo(frames, 0);
    constexpr std::size_t kRow = motion::kChannelCount * sizeof(double);
    for (std::size_t f = 0; f < frames; ++f)
      redo[f] = std::memcmp(planted.degrees.data() + f * motion::kChannelCount,
                            planted.posed.data() + f * motion::kChannelCount, kRow) != 0;
    // (Its bones are the planter's, so it is posed from the danced turns.)
    const std::size_t bones = legs_from_;
    refind_contacts(
        body, redo,
        [&](std::size_t f, Body::Pose& pose) {
          body.pose_from(planted.degrees.data() + f * motion::kChannelCount, legs_from_,
                         std::span(planted.danced_turns).subspan(f * bones, bones), pose);
          keep_legs(f, pose);
        },
        p, planted.posed_contacts);
  }
  planted.posed = planted.degrees;
  planted.posed_on = &body;
  return planted.posed_contacts;
}

void LegPlanter::touch_down(const Body& seen, std::span<const double> height, double fps,
                            const GroundingParameters& p, const Contacts& seen_contacts,
                            Planted& planted) const {
  const std::size_t frames = height.size();
  // On the grounded body's own points when its bones are the planter's (its
  // contacts and legs are at hand), else on the planter's bone ends.
  const bool own = legs_at_hand(seen, p, planted);
  const Soles soles = soles_of(own ? seen : body_);
  const std::vector<LegFrame>& now = planted.legs;
  // How far each foot's lowest point, and the body's, hang above the floor,
  // on the grounded body (a rig's own soles; the legs are the dancer's, so a
  // rig's foot reaches about as far as the dancer's is sent).
  const auto gap = [&](std::size_t part, std::size_t f) {
    return (part < 2 ? seen_contacts.part_lowest[part][f] : seen_contacts.lowest[f]) + height[f] -
           seen.floor();
  };
  // A foot that reached down in an earlier round sits at touch_gap to a
  // rounding: a micrometre more is hanging (else a rounding would decide
  // where a stretch starts, and so where its foot is held).
  const double touch = p.touch_gap, hanging = p.touch_gap + 1e-6;
  for (std::size_t f = 0; f < frames;) {
    if (gap(2, f) <= hanging) {
      ++f;
      continue;
    }
    // A stretch hanging above the floor: the foot lower over it reaches down,
    // from where its own gap first exceeds touch_gap to where it last does, so
    // that the reach starts and ends at nothing (GROUNDING.md, "Reaching down").
    std::size_t last = f;
    while (last + 1 < frames && gap(2, last + 1) > hanging) ++last;
    double sum[2] = {0.0, 0.0};
    for (std::size_t k = f; k <= last; ++k)
      for (std::size_t side = 0; side < 2; ++side) sum[side] += gap(side, k);
    const std::size_t side = sum[0] <= sum[1] ? 0 : 1;
    std::size_t first = f;
    while (first > 0 && gap(side, first - 1) > hanging) --first;
    while (last + 1 < frames && gap(side, last + 1) > hanging) ++last;
    const Leg& leg = legs_[side];
    // The foot that reaches down stays where it was when the stretch began
    // (it is on the floor: it does not slide), going back to its danced
    // place over the stretch's last `ease` frames.
    const Vec3 held = now[first].ankle[side];
    const Vec3 held_pointing = rotation::rotate(now[first].foot[side], leg.foot_direction);
    const std::size_t ease = std::min<std::size_t>(
        std::max<std::size_t>(1, std::lround(p.plant_out_seconds * fps)), (last - first) / 2 + 1);
    for (std::size_t k = first; k <= last; ++k) {
      double* row = planted.degrees.data() + k * motion::kChannelCount;
      const LegFrame& frame = now[k];
      // Relative to the root (a solve reads only the hip-to-ankle line): the
      // sole goes down by what it hangs above touch_gap.
      const double down = gap(side, k) - touch;
      const double sole = frame.ankle[side][2] + soles.lowest(side, frame.foot[side]);
      Vec3 at = frame.ankle[side];
      at[2] -= down;
      const double back = k + ease > last
                              ? static_cast<double>(k + ease - last) / static_cast<double>(ease + 1)
                              : 0.0;
      for (std::size_t d = 0; d < 2; ++d) at[d] = held[d] + back * (at[d] - held[d]);
      // Out of the leg's reach straight down (a foot swung out and up), it
      // reaches in toward the hip across the floor, as far as needed to
      // touch it (or as near as the straight leg takes it).
      {
        const Vec3& hip = frame.hip[side];
        const double reach = leg.reach(p);
        const double dz = at[2] - hip[2];
        const double across = std::hypot(at[0] - hip[0], at[1] - hip[1]);
        const double room = std::sqrt(std::max(0.0, reach * reach - dz * dz));
        if (across > room && across > 0.0) {
          const double keep = room / across;
          at[0] = hip[0] + keep * (at[0] - hip[0]);
          at[1] = hip[1] + keep * (at[1] - hip[1]);
        }
      }
      const Vec3 pointing = direction_toward(
          held_pointing, rotation::rotate(frame.foot[side], leg.foot_direction), back);
      LegPose pose;
      auto moved = move_sole(leg, frame, side, row, at, pointing, sole, -down, soles, pose);
      // A reach the limits send through the floor (they turn the foot as the
      // ankle goes down) reaches half as far, then a quarter, so that the
      // frame does not keep its danced leg among frames that reached.
      for (double share = 0.5; moved && -*moved > gap(side, k) && share >= 0.25; share *= 0.5) {
        Vec3 nearer = at;
        nearer[2] += (1.0 - share) * down;
        moved =
            move_sole(leg, frame, side, row, nearer, pointing, sole, -share * down, soles, pose);
      }
      // Only a reach that lowers the foot and leaves it out of the floor is
      // kept (a solve the limits turn aside could do neither).
      if (moved && -*moved > 0.0 && -*moved <= gap(side, k))
        for (const auto& [c, angle] : pose.angles) row[c] = angle;
    }
    f = last + 1;
  }
}

std::optional<double> LegPlanter::move_sole(const Leg& leg, const LegFrame& frame, std::size_t side,
                                            const double* row, Vec3 at, const Vec3& pointing,
                                            double sole, double by, const Soles& soles,
                                            LegPose& pose) const {
  // The ankle's height offset is found as a root of moved(offset) = by: the
  // first step takes the sole to move as the ankle does, later ones the
  // secant through the last two solves (where its slope is within reason:
  // the limits can turn the foot as the ankle goes, so that the sole moves
  // more or less than the ankle, or the other way). The best solve is kept.
  std::optional<double> moved;
  LegPose trial;
  double offset = 0.0, last_offset = 0.0, last_moved = 0.0;
  for (int round = 0; round < kSoleMoveSolves; ++round) {
    Vec3 target = at;
    target[2] += offset;
    if (!solve(leg, frame.thigh[side], frame.hips, row, frame.hip[side], target, pointing, trial))
      break;
    const double now = trial.ankle[2] + soles.lowest(side, trial.foot) - sole;
    if (!moved || std::abs(by - now) < std::abs(by - *moved)) moved = now, pose = trial;
    if (std::abs(by - now) < 1e-3) break;
    double next = offset + (by - now);
    if (round > 0 && now != last_moved) {
      const double slope = (now - last_moved) / (offset - last_offset);
      if (slope > 0.2 && slope < 5.0) next = offset + (by - now) / slope;
    }
    last_offset = offset, last_moved = now;
    offset = next;
  }
  return moved;
}

bool LegPlanter::legs_at_hand(const Body& seen, const GroundingParameters& p,
                              Planted& planted) const {
  const std::size_t frames = planted.degrees.size() / motion::kChannelCount;
  if (body_.same_bones(seen) && planted.legs.size() == frames) return true;
  planted.legs.resize(frames);
  contacts(body_, planted.degrees, planted, p, false,
           [&](std::size_t f, const Body::Pose& pose) { planted.legs[f] = leg_frame(pose); });
  return false;
}

bool LegPlanter::lift_swinging(const Body& seen, double fps, const GroundingParameters& p,
                               const Contacts& seen_contacts, Planted& planted) const {
  const std::size_t frames = seen_contacts.frames;
  if (frames == 0 || planted.held[0].size() != frames) return false;
  const bool own = legs_at_hand(seen, p, planted);
  const std::vector<LegFrame>& now = planted.legs;
  const Soles soles = soles_of(own ? seen : body_);
  const auto swinging = [&](std::size_t side, std::size_t f) {
    return planted.held[side][f] < 0.5;
  };
  // The hips' height as the rest of the body asks for it: the lowest point
  // of the parts other than a swinging foot (where both feet swing, the
  // whole body's), at no more than the vertical acceleration.
  std::vector<double> wanted(frames), height(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    double low = seen_contacts.part_lowest[2][f];
    for (std::size_t side = 0; side < 2; ++side)
      if (!swinging(side, f)) low = std::min(low, seen_contacts.part_lowest[side][f]);
    if (!std::isfinite(low)) low = seen_contacts.lowest[f];
    wanted[f] = seen.floor() - low;
  }
  bounded_bend_above(wanted, vertical_bend(p, fps), height);
  bool lifted_any = false;
  for (std::size_t side = 0; side < 2; ++side) {
    const Leg& leg = legs_[side];
    for (std::size_t f = 0; f < frames; ++f) {
      if (!swinging(side, f)) continue;
      // As plant_once clears a swinging foot: the floor, and the swing
      // clearance while the other foot carries the weight.
      const double clear =
          seen.floor() + p.swing_clearance * swing_clearance_share(planted.held[1 - side][f]);
      const double miss = clear - (seen_contacts.part_lowest[side][f] + height[f]);
      if (!(miss > 1e-4)) continue;
      const LegFrame& frame = now[f];
      double* row = planted.degrees.data() + f * motion::kChannelCount;
      const double sole = frame.ankle[side][2] + soles.lowest(side, frame.foot[side]);
      const Vec3 pointing = rotation::rotate(frame.foot[side], leg.foot_direction);
      Vec3 at = frame.ankle[side];
      at[2] += miss;
      LegPose pose;
      if (!move_sole(leg, frame, side, row, at, pointing, sole, miss, soles, pose)) continue;
      for (const auto& [c, angle] : pose.angles) row[c] = angle;
      lifted_any = true;
    }
  }
  return lifted_any;
}

bool LegPlanter::hold_on_soles(const Body& seen, const GroundingParameters& p,
                               Planted& planted) const {
  const std::size_t frames = planted.degrees.size() / motion::kChannelCount;
  if (frames == 0 || planted.held[0].size() != frames) return false;
  // The legs as the dance now has them: posed with the contacts on the
  // grounded body when its bones are the planter's, else on the planter's.
  const bool own = body_.same_bones(seen);
  if (own) planted.legs.resize(frames);
  Contacts rig = contacts(seen, planted.degrees, planted, p, true,
                          own ? PoseVisitor([&](std::size_t f, const Body::Pose& pose) {
                            planted.legs[f] = leg_frame(pose);
                          })
                              : PoseVisitor{});
  if (own) {
    // The dance just posed is kept as the one planted_contacts last posed
    // (its contacts are the same to the bit without the moves: a frame's
    // depend on its pose alone), so that the grounding's next contacts pose
    // only the frames moved below, not every frame the second pass changed.
    planted.posed.assign(planted.degrees.begin(), planted.degrees.end());
    planted.posed_on = &seen;
  } else {
    legs_at_hand(seen, p, planted);
  }
  const std::vector<LegFrame>& now = planted.legs;
  const Soles soles = soles_of(own ? seen : body_);
  bool moved_any = false;
  for (std::size_t side = 0; side < 2; ++side) {
    const Leg& leg = legs_[side];
    const std::vector<double>& shift = rig.shift[side];
    double dx = 0.0, dy = 0.0;  // the rig's patch's move since the run began
    for (std::size_t f = 0; f < frames; ++f) {
      if (planted.held[side][f] < 1.0) {
        dx = dy = 0.0;
        continue;
      }
      if (f > 0 && planted.held[side][f - 1] >= 1.0) dx += shift[2 * f], dy += shift[2 * f + 1];
      if (std::hypot(dx, dy) < 1e-4) continue;
      const LegFrame& frame = now[f];
      double* row = planted.degrees.data() + f * motion::kChannelCount;
      const Vec3& ankle = frame.ankle[side];
      const Vec3 pointing = rotation::rotate(frame.foot[side], leg.foot_direction);
      // The ankle moved across the floor turns the shin, and the foot with it:
      // it is sent up or down until the sole is back at its height, and the
      // move kept only where that comes within a millimetre (near the leg's
      // reach or its limits it would lift or sink the sole).
      const double sole = ankle[2] + soles.lowest(side, frame.foot[side]);
      LegPose pose;
      const std::optional<double> moved =
          move_sole(leg, frame, side, row, {ankle[0] - dx, ankle[1] - dy, ankle[2]}, pointing, sole,
                    0.0, soles, pose);
      if (!moved || std::abs(*moved) >= 1e-3) continue;
      for (const auto& [c, angle] : pose.angles) row[c] = angle;
      moved_any = true;
    }
  }
  if (own) {
    planted.posed_contacts = std::move(rig);
    for (auto& shift : planted.posed_contacts.shift) shift.clear();
  }
  return moved_any;
}

std::size_t LegPlanter::bridge_flips(std::span<const double> danced, double fps,
                                     const GroundingParameters& p, Planted& planted) const {
  const std::size_t frames = planted.degrees.size() / motion::kChannelCount;
  if (danced.size() != planted.degrees.size())
    throw std::invalid_argument("bridge_flips: the danced and the planted dance differ in length");
  const auto longest = static_cast<std::size_t>(std::lround(p.flip_seconds * fps));
  std::size_t bridged = 0;
  for (const Leg& leg : legs_) {
    const std::array<std::size_t, 5> channels = leg.channels();
    const auto correction = [&](std::size_t f, std::size_t k) {
      const std::size_t at = f * motion::kChannelCount + channels[k];
      return planted.degrees[at] - danced[at];
    };
    // How far apart two frames' corrections are: their largest difference.
    const auto apart = [&](std::size_t a, std::size_t b) {
      double most = 0.0;
      for (std::size_t k = 0; k < channels.size(); ++k)
        most = std::max(most, std::abs(correction(a, k) - correction(b, k)));
      return most;
    };
    // Shortest flips first: frames `before` and `after` = before + length + 1
    // agree, some frame between is a flip away from `before`.
    for (std::size_t length = 1; length <= longest; ++length)
      for (std::size_t before = 0; before + length + 1 < frames; ++before) {
        const std::size_t after = before + length + 1;
        if (apart(before, after) > p.flip_return_degrees) continue;
        bool flipped = false;
        for (std::size_t f = before + 1; f < after && !flipped; ++f)
          flipped = apart(before, f) >= p.flip_degrees;
        if (!flipped) continue;
        for (std::size_t f = before + 1; f < after; ++f) {
          const double t = static_cast<double>(f - before) / static_cast<double>(length + 1);
          for (std::size_t k = 0; k < channels.size(); ++k) {
            const double eased =
                correction(before, k) + t * (correction(after, k) - correction(before, k));
            const std::size_t at = f * motion::kChannelCount + channels[k];
            const auto& channel = map_.channels[channels[k]];
            planted.degrees[at] =
                std::clamp(danced[at] + eased, channel.min_degrees, channel.max_degrees);
          }
          ++bridged;
        }
      }
  }
  return bridged;
}

bool LegPlanter::lift_clear(const Leg& leg, std::size_t side, const Quaternion& thigh,
                            const Quaternion& hips, const double* row, const Vec3& hip,
                            const Vec3& ankle, const Vec3& pointing, const Soles& soles,
                            double clear, double lift, bool refuse_slow, LegPose& pose) const {
  // Sent higher by what each solve still misses: a limit can keep the foot
  // short of where it was sent.
  bool kept = false;
  double was_short = lift;
  LegPose trial;
  for (int round = 0; round < 3; ++round) {
    if (!solve(leg, thigh, hips, row, hip, {ankle[0], ankle[1], ankle[2] + lift}, pointing, trial))
      break;
    const double short_by = clear - (trial.ankle[2] + soles.lowest(side, trial.foot));
    // (With the knee at its limit a higher target only swings the thigh up
    // toward it.)
    if (refuse_slow && round > 0 && short_by > 0.5 * was_short) break;
    pose = trial;
    kept = true;
    if (short_by < 1e-4) break;
    lift += short_by;
    was_short = short_by;
  }
  return kept;
}

void LegPlanter::plant_once(std::span<const double> degrees, const std::vector<LegFrame>& danced,
                            const Contacts& contacts, double floor, const Soles& soles, double fps,
                            const GroundingParameters& p, int sole_rounds, std::vector<double>& out,
                            std::array<std::vector<double>, 2>& held_out) const {
  out.assign(degrees.begin(), degrees.end());
  const std::size_t frames = contacts.frames;
  held_out = {std::vector<double>(frames, 0.0), std::vector<double>(frames, 0.0)};
  if (frames == 0) return;
  const auto count = [&](double seconds) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(seconds * fps)));
  };
  const std::size_t ease_in = count(p.plant_in_seconds), ease_out = count(p.plant_out_seconds);
  // The hips stay above their spot across the floor (the held legs carry the
  // steps); only their height moves.
  const auto shifted = [](const Vec3& v, std::size_t, double up) {
    return Vec3{v[0], v[1], v[2] + up};
  };

  // The hips' height as danced: the lowest point on the floor, smoothed.
  const Bend bend = vertical_bend(p, fps);
  std::vector<double> wanted(frames), height(frames);
  for (std::size_t f = 0; f < frames; ++f) wanted[f] = floor - contacts.lowest[f];
  bounded_bend_above(wanted, bend, height);
  const std::vector<double> z0(height);

  // Every foot's plants (where it came down, its lowest point on the floor,
  // its direction kept), one per stance, and at each frame how firmly it is
  // held and by which plant (read only where it is held at all).
  struct Plant {
    Vec3 ankle{}, pointing{};
    std::array<double, 2> patch{};  // where the sole meets the floor, across it
  };
  const auto plant_of = [&](std::size_t side, std::size_t f) {
    const Vec3& ankle = danced[f].ankle[side];
    const Quaternion& foot = danced[f].foot[side];
    const auto sole = soles.contact(side, foot, p.patch_height);
    return Plant{{ankle[0], ankle[1], floor - sole.lowest},
                 rotation::rotate(foot, legs_[side].foot_direction),
                 {ankle[0] + sole.across[0], ankle[1] + sole.across[1]}};
  };
  // The highest the hips may be at frame f for the leg to reach `plant`, and
  // whether it reaches it without the hips crouching deeper than
  // deepest_crouch below their danced height.
  const auto highest_for = [&](std::size_t side, const Plant& plant, std::size_t f) {
    const Leg& leg = legs_[side];
    const Vec3& hip = danced[f].hip[side];
    const double reach = leg.reach(p);
    const Vec3& ankle = plant.ankle;
    const double sideways = std::hypot(ankle[0] - hip[0], ankle[1] - hip[1]);
    if (sideways >= reach) return -std::numeric_limits<double>::infinity();
    return ankle[2] - hip[2] + std::sqrt(reach * reach - sideways * sideways);
  };
  const auto reaches = [&](std::size_t side, const Plant& plant, std::size_t f) {
    return highest_for(side, plant, f) >= z0[f] - p.deepest_crouch;
  };
  std::array<std::vector<double>, 2> weight{std::vector<double>(frames, 0.0),
                                            std::vector<double>(frames, 0.0)};
  std::array<std::vector<Plant>, 2> plants;
  std::array<std::vector<char>, 2> letting_go{std::vector<char>(frames, 0),
                                              std::vector<char>(frames, 0)};
  std::array<std::vector<std::uint32_t>, 2> plant_at{std::vector<std::uint32_t>(frames, 0),
                                                     std::vector<std::uint32_t>(frames, 0)};
  for (std::size_t side = 0; side < 2; ++side) {
    // A stance whose plant the leg can no longer reach lets go of it there,
    // and the foot comes down anew once it has let go (it steps again).
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (auto [first, last] :
         stances(contacts, side, p.contact_band, count(p.shortest_stance_seconds), ease_out)) {
      while (first <= last) {
        const Plant plant = plant_of(side, first);
        std::size_t end = first;
        while (end < last && reaches(side, plant, end + 1)) ++end;
        runs.emplace_back(first, end);
        plants[side].push_back(plant);
        first = end + 1 + ease_out;
      }
    }
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto [first, last] = runs[r];
      const std::size_t end = std::min(frames, last + 1 + ease_out);
      const std::size_t stop = r + 1 < runs.size() ? std::min(end, runs[r + 1].first) : end;
      for (std::size_t f = first; f < stop; ++f) {
        // Held from the start when the dance starts on that foot; else eased in.
        const double in =
            first == 0
                ? 1.0
                : std::min(1.0, static_cast<double>(f - first + 1) / static_cast<double>(ease_in));
        weight[side][f] =
            f <= last ? in
                      : 1.0 - static_cast<double>(f - last) / static_cast<double>(ease_out + 1);
        letting_go[side][f] = f > last;
        plant_at[side][f] = static_cast<std::uint32_t>(r);
      }
    }
  }

  // The hips come down where a held leg would not reach its plant from
  // there; then the highest path below that whose velocity never jumps, so
  // that the held legs always reach (GROUNDING.md, "Planted feet"). A foot
  // not held never pushes the hips up: its leg bends out of the floor instead
  // (below).
  for (std::size_t f = 0; f < frames; ++f) {
    double highest = INFINITY;
    for (std::size_t side = 0; side < 2; ++side) {
      if (weight[side][f] < 0.5) continue;
      const Plant& plant = plants[side][plant_at[side][f]];
      // A plant let go of that is out of reach does not pull the hips down.
      if (reaches(side, plant, f)) highest = std::min(highest, highest_for(side, plant, f));
    }
    wanted[f] = std::min(height[f], highest);
  }
  bounded_bend_below(wanted, bend, height);

  // The held foot at its plant, its lowest point on the floor: where the
  // limits turn the foot from its planted direction its sole meets the floor
  // elsewhere, so the ankle is sent up or down by what that misses.
  const auto hold = [&](std::size_t side, std::size_t f, const Vec3& hip, LegPose& pose) {
    const Leg& leg = legs_[side];
    const Plant& plant = plants[side][plant_at[side][f]];
    const double* row = degrees.data() + f * motion::kChannelCount;
    const auto solve_at = [&](const Vec3& ankle, LegPose& solved) {
      return solve(leg, danced[f].thigh[side], danced[f].hips, row, hip, ankle, plant.pointing,
                   solved);
    };
    // A solved pose's sole: how far it misses the floor (up: > 0), and how
    // far its contact patch misses the plant's across the floor.
    struct Miss {
      double up, dx, dy;
    };
    const auto miss_of = [&](const LegPose& posed) {
      const auto sole = soles.contact(side, posed.foot, p.patch_height);
      return Miss{floor - (posed.ankle[2] + sole.lowest),
                  plant.patch[0] - (posed.ankle[0] + sole.across[0]),
                  plant.patch[1] - (posed.ankle[1] + sole.across[1])};
    };
    if (!solve_at(plant.ankle, pose)) return false;
    const Miss first = miss_of(pose);
    // Held by its ankle and direction alone, a foot's sole still slid across
    // the floor (measured on the shared songs: a median 0.035 to 0.065 m/s
    // while held): the foot can still turn about its direction, which the leg
    // has no ankle roll to undo, and the limits can turn it off its plant.
    // So the ankle is also moved across the floor by what the sole's contact
    // patch misses its place at the plant, and that pose kept if its sole is
    // on the floor; near the leg's reach the move can cost the floor, and then
    // the foot is held by its ankle alone, sent up or down by what its sole
    // misses (GROUNDING.md, "The sole held").
    LegPose moved = pose;
    Vec3 to = plant.ankle;
    Miss miss = first;
    for (int round = 0; round < sole_rounds; ++round) {
      if (std::abs(miss.up) < 1e-3 && std::hypot(miss.dx, miss.dy) < 5e-4) {
        pose = moved;
        return true;
      }
      to[0] += miss.dx, to[1] += miss.dy, to[2] += miss.up;
      if (!solve_at(to, moved)) break;
      miss = miss_of(moved);
    }
    if (std::abs(miss.up) < 1e-3) {
      pose = moved;
      return true;
    }
    if (std::abs(first.up) >= 1e-3) {
      LegPose again;
      if (solve_at({plant.ankle[0], plant.ankle[1], plant.ankle[2] + first.up}, again))
        pose = again;
    }
    return true;
  };

  for (std::size_t side = 0; side < 2; ++side) {
    const Leg& leg = legs_[side];
    LegPose last_held{};
    bool has_last_held = false;
    for (std::size_t f = 0; f < frames; ++f) {
      const double held = weight[side][f];
      const double* row = degrees.data() + f * motion::kChannelCount;
      const Vec3 hip = shifted(danced[f].hip[side], f, height[f]);
      // The share of the leg not held dances as danced, but never into the
      // floor: where its lowest end would go below it (or below the swing
      // clearance, while the other foot carries the weight) the ankle is
      // lifted straight up, the foot keeping its danced direction.
      LegPose swung{}, planted{};
      bool lifted = false;
      const double other = swing_clearance_share(weight[1 - side][f]);
      if (held < 1.0) {
        const Vec3 ankle = shifted(danced[f].ankle[side], f, height[f]);
        const Quaternion& foot = danced[f].foot[side];
        const double above = floor + p.swing_clearance * other;
        const double lift = above - (ankle[2] + soles.lowest(side, foot));
        const Vec3 pointing = rotation::rotate(foot, leg.foot_direction);
        lifted = lift > 0.0 && lift_clear(leg, side, danced[f].thigh[side], danced[f].hips, row,
                                          hip, ankle, pointing, soles, above, lift, false, swung);
      }
      // Letting go, the leg leaves from the angles it was last held with: a
      // hold solved at the plant as the hips and the danced leg move away
      // could take another turn within the thigh's limits each frame.
      bool holding = false;
      if (held > 0.0 && letting_go[side][f] && has_last_held) {
        planted = last_held;
        holding = true;
      } else {
        holding = held > 0.0 && hold(side, f, hip, planted);
        if (!letting_go[side][f]) {
          has_last_held = holding;
          if (holding) last_held = planted;
        }
      }
      if (!lifted && !holding) continue;
      double* target = out.data() + f * motion::kChannelCount;
      // Held or free outright each angle is the held or the free one; coming
      // down on its plant or letting go of it, the two legs' angles are
      // blended by the hold, so that each frame's leg is near the last's, and
      // where that takes the foot into the floor its ankle is lifted out of
      // it, the leg solved from the blended one (GROUNDING.md, "Easing in and
      // out": easing the foot in space instead flipped the leg across its
      // limits between frames).
      LegPose eased = holding ? planted : swung;
      for (std::size_t k = 0; k < eased.angles.size(); ++k) {
        const std::size_t c = eased.angles[k].first;
        const double free = lifted ? swung.angles[k].second : row[c];
        eased.angles[k].second = holding ? free + held * (planted.angles[k].second - free) : free;
      }
      if (holding && held < 1.0) {
        pose_leg(leg, danced[f].hips, hip, eased);
        // Clear of the floor by the share of the swing clearance it is free:
        // a foot let go of peels off the floor instead of dragging along it.
        const double clear = floor + (1.0 - held) * p.swing_clearance * other;
        const double lift = clear - (eased.ankle[2] + soles.lowest(side, eased.foot));
        if (lift > 0.0) {
          // Solved from the blended leg, keeping no direction (the foot keeps
          // its blended angle): no twist to search.
          std::array<double, motion::kChannelCount> eased_row{};
          std::copy_n(row, motion::kChannelCount, eased_row.begin());
          for (const auto& [c, angle] : eased.angles) eased_row[c] = angle;
          const LegPose blended = eased;
          lift_clear(leg, side, blended.thigh, danced[f].hips, eased_row.data(), hip, blended.ankle,
                     Vec3{0.0, 0.0, 0.0}, soles, clear, lift, true, eased);
        }
      }
      for (const auto& [c, angle] : eased.angles) target[c] = angle;
    }
  }
  held_out = std::move(weight);
}

}  // namespace dancevo::grounding
