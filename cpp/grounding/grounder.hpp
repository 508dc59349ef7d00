#pragma once
// Grounding: a root translation per frame that puts a dancing body on the
// floor and keeps its supporting foot where it landed (GROUNDING.md has the
// method and its formulas). One Grounder per rig (the dancers share one); it
// grounds any number of dances of that rig.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/reuse_pool.hpp"
#include "grounding/body.hpp"
#include "grounding/parameters.hpp"
#include "grounding/planted_legs.hpp"
#include "grounding/rest_skeleton.hpp"
#include "motion/bone_map.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::grounding {

struct RootPath {
  std::size_t frames = 0;
  // frames x 34: the dance with its feet planted (the legs changed while a
  // foot is on the floor; the given dance when plant_feet is off).
  std::vector<double> degrees;
  // frames x 3: the root bone's pose-bone location (its own rest axes, the
  // armature's units), what the keys hold.
  std::vector<double> location;
  // frames x 3: the same move in the world, metres.
  std::vector<double> translation;
  // Per frame: the part carrying the weight (0 left foot, 1 right foot, 2 the
  // rest of the body).
  std::vector<unsigned char> support;
};

class Grounder {
 public:
  // `map` says which bones the dance turns and which carry the root motion
  // and the soles; `skeleton` is the rig at rest; `points` the body's surface
  // (empty: the ends of the bones); `floor` its height (empty: the soles' rest
  // height). InputError(source, ...) for anything Body refuses and for
  // unusable parameters.
  Grounder(const motion::ChannelMap& body, const motion::BoneMap& map, RestSkeleton skeleton,
           std::vector<BodyPoint> points, std::optional<double> floor,
           const std::filesystem::path& source, double facing_degrees = 0.0,
           GroundingParameters parameters = {});

  const Body& body() const noexcept { return body_; }
  const GroundingParameters& parameters() const noexcept { return parameters_; }

  // degrees: frames x 34, frame f at time f / fps. InputError("<memory>", ...)
  // for a size that is not whole frames, an angle that is not finite or an fps
  // that is not a positive number.
  RootPath ground(std::span<const double> degrees, double fps) const;

  // The planted dance (frames x 34, may be `degrees` itself) and the
  // locations (frames x 3), into caller memory.
  void ground_into(std::span<const double> degrees, double fps, std::span<double> planted,
                   std::span<double> location) const;

 private:
  // One grounding's buffers, kept for the next (ReusePool: the dancers'
  // grounder grounds five dances a click, each into some 11 MB for a 4-minute
  // song); as many are kept as groundings ran at once.
  struct Scratch {
    LegPlanter::Planted planted;
    RootPath path;
  };
  // The grounding, into scratch.path (ground and ground_into copy it out).
  const RootPath& ground_in(std::span<const double> degrees, double fps, Scratch& scratch) const;

  Body body_;
  GroundingParameters parameters_;
  LegPlanter planter_;
  // (Shared by the copies of a grounder, which ground alike.)
  std::shared_ptr<ReusePool<Scratch>> scratch_ = std::make_shared<ReusePool<Scratch>>();
};

// Several dances of the same rig (e.g. the five dancers): planted dances into
// `planted` (dances x frames x 34), locations into `locations` (dances x
// frames x 3), spread over the cores. Every dance is checked before any work
// starts.
void ground_all_into(const Grounder& grounder, std::span<const std::span<const double>> dances,
                     double fps, std::span<double> planted, std::span<double> locations);

}  // namespace dancevo::grounding
