#include "grounding/grounder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>

#include "common/errors.hpp"
#include "grounding/contacts.hpp"
#include "grounding/envelope.hpp"
#include "grounding/support.hpp"
#include "motion/retarget_math.hpp"

namespace dancevo::grounding {

namespace {

namespace rotation = motion::rotation;
const char* const kMemory = "<memory>";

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

// The horizontal path: the wanted moves with their changes bounded, plus the
// pull home (GROUNDING.md, "Across the floor"). Per frame, x then y.
std::vector<double> horizontal_path(const std::vector<double>& wanted, double fps,
                                    const GroundingParameters& p) {
  const std::size_t frames = wanted.size() / 2;
  std::vector<double> moves(wanted.size());
  limit_changes(wanted, 2, p.max_horizontal_acceleration / (fps * fps), moves);
  std::vector<double> path(wanted.size(), 0.0);
  const double fastest = p.max_pull_speed / fps;
  const double pull_change = p.pull_acceleration / (fps * fps);
  const double rate = 1.0 / (p.pull_seconds * fps);
  double x = 0.0, y = 0.0, ux = 0.0, uy = 0.0;
  for (std::size_t f = 1; f < frames; ++f) {
    const double away = std::hypot(x, y);
    double want_x = 0.0, want_y = 0.0;
    if (away > p.lane_radius) {
      const double speed = std::min(fastest, (away - p.lane_radius) * rate);
      want_x = -x / away * speed;
      want_y = -y / away * speed;
    }
    const double cx = want_x - ux, cy = want_y - uy, change = std::hypot(cx, cy);
    const double keep = change > pull_change ? pull_change / change : 1.0;
    ux += keep * cx;
    uy += keep * cy;
    x += moves[2 * f] + ux;
    y += moves[2 * f + 1] + uy;
    path[2 * f] = x;
    path[2 * f + 1] = y;
  }
  return path;
}

}  // namespace

Grounder::Grounder(const motion::ChannelMap& body, const motion::BoneMap& map,
                   RestSkeleton skeleton, std::vector<BodyPoint> points,
                   std::optional<double> floor, const std::filesystem::path& source,
                   double facing_degrees, GroundingParameters parameters)
    : body_(body, map, std::move(skeleton), std::move(points), floor, source, facing_degrees),
      parameters_(checked(parameters, source)) {}

RootPath Grounder::ground(std::span<const double> degrees, double fps) const {
  const std::size_t frames = checked_frames(degrees, fps);
  const Contacts contacts = find_contacts(body_, degrees, parameters_);
  const Support support = find_support(contacts, fps, parameters_);

  // Up and down: the lowest point on the floor, the velocity never jumping.
  std::vector<double> wanted_height(frames), height(frames);
  for (std::size_t f = 0; f < frames; ++f) wanted_height[f] = body_.floor() - contacts.lowest[f];
  bounded_bend_above(wanted_height, parameters_.max_vertical_acceleration / (fps * fps), height);
  const std::vector<double> across = horizontal_path(support.wanted_move, fps, parameters_);

  RootPath path;
  path.frames = frames;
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

void Grounder::ground_into(std::span<const double> degrees, double fps,
                           std::span<double> location) const {
  const std::size_t frames = checked_frames(degrees, fps);
  if (location.size() != 3 * frames)
    throw InputError(kMemory, "grounding: the location buffer holds " +
                                  std::to_string(location.size()) + " values, expected " +
                                  std::to_string(frames) + " frames x 3");
  const RootPath path = ground(degrees, fps);
  std::copy(path.location.begin(), path.location.end(), location.begin());
}

void ground_all_into(const Grounder& grounder, std::span<const std::span<const double>> dances,
                     double fps, std::span<double> locations) {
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
  if (locations.size() != dances.size() * frames * 3)
    throw InputError(kMemory, "grounding: the location block holds " +
                                  std::to_string(locations.size()) + " values, expected " +
                                  std::to_string(dances.size()) + " dances x " +
                                  std::to_string(frames) + " frames x 3");
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  const auto work = [&]() noexcept {
    for (std::size_t d = next++; d < dances.size(); d = next++) {
      try {
        grounder.ground_into(dances[d], fps, locations.subspan(d * frames * 3, frames * 3));
      } catch (...) {
        const std::lock_guard lock(failure_lock);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t helpers =
        std::min(cores, dances.size()) - std::min<std::size_t>(1, dances.size());
    std::vector<std::jthread> threads;
    try {
      threads.reserve(helpers);
      for (std::size_t i = 0; i < helpers; ++i) threads.emplace_back(work);
    } catch (const std::system_error&) {
      // Fewer helpers than hoped; the work queue still gets done.
    } catch (const std::bad_alloc&) {
    }
    work();
  }  // the jthreads join here
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dancevo::grounding
