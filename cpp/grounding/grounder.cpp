#include "grounding/grounder.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "common/parallel.hpp"
#include "grounding/contacts.hpp"
#include "grounding/envelope.hpp"
#include "grounding/support.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

namespace {

namespace rotation = motion::rotation;
const char* const kMemory = "<memory>";
// Rounds of lifting the swinging feet by the body's own soles (LegPlanter::lift_swinging).
constexpr int kSwingLiftRounds = 2;
// Rounds of holding the held feet on the body's own soles (LegPlanter::hold_on_soles):
// a second held the bakes a little better but cost a grounded click 0.045 s (GROUNDING.md).
constexpr int kSoleHoldPasses = 1;

GroundingParameters checked(const GroundingParameters& parameters,
                            const std::filesystem::path& source) {
  if (const auto problem = find_grounding_problem(parameters))
    throw InputError(source, "grounding: " + *problem);
  return parameters;
}

std::size_t checked_frames(std::span<const double> degrees, double fps) {
  if (!(std::isfinite(fps) && fps > 0.0))
    throw InputError(kMemory, "grounding: fps must be a positive number");
  if (degrees.size() % motion::kChannelCount != 0)
    throw InputError(kMemory, "grounding: the dance holds " + std::to_string(degrees.size()) +
                                  " angles, not whole frames of 34");
  const auto bad = std::find_if(degrees.begin(), degrees.end(),
                                [](double angle) { return !std::isfinite(angle); });
  if (bad != degrees.end()) {
    const auto index = static_cast<std::size_t>(bad - degrees.begin());
    throw InputError(kMemory, "grounding: the angle of frame " +
                                  std::to_string(index / motion::kChannelCount) + ", channel " +
                                  std::to_string(index % motion::kChannelCount) +
                                  " is not a number");
  }
  return degrees.size() / motion::kChannelCount;
}

}  // namespace

Grounder::Grounder(const motion::ChannelMap& body, const motion::BoneMap& map,
                   RestSkeleton skeleton, std::vector<BodyPoint> points,
                   std::optional<double> floor, const std::filesystem::path& source,
                   double facing_degrees, GroundingParameters parameters)
    : body_(body, map, std::move(skeleton), std::move(points), floor, source, facing_degrees),
      parameters_(checked(parameters, source)),
      planter_(body, body_) {}

RootPath Grounder::ground(std::span<const double> danced, double fps) const {
  const auto scratch = scratch_->lease();
  return ground_in(danced, fps, *scratch);  // (a copy: the caller's own)
}

const RootPath& Grounder::ground_in(std::span<const double> danced, double fps,
                                    Scratch& scratch) const {
  const std::size_t frames = checked_frames(danced, fps);
  LegPlanter::Planted& planted = scratch.planted;
  if (parameters_.plant_feet) {
    planter_.plant(body_, danced, fps, parameters_, planted);
    // Held feet held on the body's own soles (a rig's were held on the dancer's).
    for (int round = 0; round < kSoleHoldPasses; ++round)
      if (!planter_.hold_on_soles(body_, parameters_, planted)) break;
    // Before the swinging feet are lifted and the hanging ones reach down,
    // so that those see (and keep out of the floor) the legs bridged.
    planter_.bridge_flips(danced, fps, parameters_, planted);
  }
  // The contacts of the dance as it now is: with planted feet they are
  // planted.posed_contacts, which each planted_contacts() below refreshes in
  // place (only the frames whose angles changed are posed again).
  Contacts unplanted;
  if (!parameters_.plant_feet) unplanted = find_contacts(body_, danced, parameters_, true);
  const Contacts& contacts =
      parameters_.plant_feet ? planter_.planted_contacts(body_, planted, parameters_) : unplanted;

  // Up and down: the lowest point on the floor, the velocity never jumping.
  const Bend bend = vertical_bend(parameters_, fps);
  std::vector<double> wanted_height(frames), height(frames);
  const auto follow = [&] {
    for (std::size_t f = 0; f < frames; ++f) wanted_height[f] = body_.floor() - contacts.lowest[f];
    bounded_bend_above(wanted_height, bend, height);
  };
  follow();
  if (parameters_.plant_feet) {
    // Swinging feet lifted out of the floor by the body's own soles (a rig's
    // were lifted by the dancer's), so that they do not send the hips up:
    // twice, as a lift changes where the feet are.
    for (int round = 0; round < kSwingLiftRounds; ++round) {
      if (!planter_.lift_swinging(body_, fps, parameters_, contacts, planted)) break;
      planter_.planted_contacts(body_, planted, parameters_);
      follow();
    }
    // Where the hips could not follow the lowest point down, a foot reaches
    // down to the floor (planted.degrees changes in place); the height is
    // then found again on that dance, which can leave new stretches hanging
    // (where a foot reaching down could not be kept), so this is done
    // touch_rounds times.
    for (int round = 0; round < parameters_.touch_rounds; ++round) {
      planter_.touch_down(body_, height, fps, parameters_, contacts, planted);
      planter_.planted_contacts(body_, planted, parameters_);
      follow();
    }
  }
  const Support support = find_support(contacts, fps, parameters_);
  // With planted feet the hips stay above their spot (the held legs carry
  // the steps); without, the root follows the supporting foot.
  const std::vector<double> across = parameters_.plant_feet
                                         ? std::vector<double>(2 * frames, 0.0)
                                         : path_across(support.wanted_move, fps, parameters_);

  RootPath& path = scratch.path;
  path.frames = frames;
  if (parameters_.plant_feet)
    path.degrees.swap(planted.degrees);  // (not read after this: the next plant() refills it)
  else
    path.degrees.assign(danced.begin(), danced.end());
  path.location.resize(3 * frames);
  path.translation.resize(3 * frames);
  path.support.assign(support.part.begin(), support.part.end());
  const motion::Quaternion turn = rotation::axis_angle(2, body_.facing_radians());
  const motion::Quaternion unrest = rotation::conjugate(body_.root_rest());
  const double per_unit = 1.0 / body_.scale();
  for (std::size_t f = 0; f < frames; ++f) {
    const Vec3 move{across[2 * f], across[2 * f + 1], height[f]};  // the common space
    const Vec3 world = rotation::rotate(turn, move);
    // The location is in the root's rest axes, after whatever turns the bone
    // it hangs from: R_r^-1 W^-1 T, in armature units.
    Vec3 local = move;
    if (!contacts.root_parent_turn.empty()) {
      const double* q = contacts.root_parent_turn.data() + 4 * f;
      local = rotation::rotate({q[0], -q[1], -q[2], -q[3]}, local);
    }
    local = rotation::rotate(unrest, local);
    for (std::size_t d = 0; d < 3; ++d) {
      path.translation[3 * f + d] = world[d];
      path.location[3 * f + d] = local[d] * per_unit;
    }
  }
  return path;
}

void Grounder::ground_into(std::span<const double> degrees, double fps, std::span<double> planted,
                           std::span<double> location) const {
  const std::size_t frames = checked_frames(degrees, fps);
  if (location.size() != 3 * frames || planted.size() != degrees.size())
    throw InputError(kMemory, "grounding: the buffers hold " + std::to_string(planted.size()) +
                                  " angles and " + std::to_string(location.size()) +
                                  " locations, expected " + std::to_string(frames) +
                                  " frames x 34 and x 3");
  const auto scratch = scratch_->lease();
  const RootPath& path = ground_in(degrees, fps, *scratch);
  std::copy(path.location.begin(), path.location.end(), location.begin());
  std::copy(path.degrees.begin(), path.degrees.end(), planted.begin());
}

void ground_all_into(const Grounder& grounder, std::span<const std::span<const double>> dances,
                     double fps, std::span<double> planted, std::span<double> locations) {
  std::size_t frames = 0;
  for (std::size_t d = 0; d < dances.size(); ++d) {
    try {
      const std::size_t these = checked_frames(dances[d], fps);
      if (d > 0 && these != frames)
        throw InputError(kMemory, "grounding: the dances have different lengths");
      frames = these;
    } catch (const InputError& error) {
      throw InputError(error.file(), "dance " + std::to_string(d) + ": " + error.problem());
    }
  }
  if (locations.size() != dances.size() * frames * 3 ||
      planted.size() != dances.size() * frames * motion::kChannelCount)
    throw InputError(kMemory, "grounding: the blocks hold " + std::to_string(planted.size()) +
                                  " angles and " + std::to_string(locations.size()) +
                                  " locations, expected " + std::to_string(dances.size()) +
                                  " dances x " + std::to_string(frames) + " frames x 34 and x 3");
  for_each_in_parallel(dances.size(), [&](std::size_t d) {
    grounder.ground_into(
        dances[d], fps,
        planted.subspan(d * frames * motion::kChannelCount, frames * motion::kChannelCount),
        locations.subspan(d * frames * 3, frames * 3));
  });
}

}  // namespace dancevo::grounding
