#pragma once
// Variants worth looking at (issue 16): a mutate click shows only four
// variants, so each should show something new. A mutate draws many candidates
// (of the whole body, and for `musical` dancers also accenting one region at a
// time: candidates_of) and shows the four that differ most from each other
// and from the parent. How, and why, in README.md ("Variants worth looking
// at").
//
// The distance of two dancers is the clip measure (measure/mutation_distance.hpp):
// each dances the song's clips from the rest pose, and the distance is the mean
// absolute joint-angle difference in degrees. Of the candidates, the four shown
// are the set S that maximises the sum of the distances over every pair of
// S + {parent}:
//
//   eligible = candidates whose distance to the parent is > 0 (a copy wastes
//              a slot) and at most the `reach_quantile` quantile of the
//              candidates' distances to the parent
//   shown    = argmax over 4-sets S of eligible of
//              sum_{a in S} d(a, parent) + sum_{a < b in S} d(a, b)
//
// (every 4-set is tried: 10,626 of 24 candidates, cheap beside the dancing;
// ties go to the set found first, candidates in the order drawn). Fewer than
// four eligible: every candidate is eligible.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "measure/clips.hpp"
#include "motion/motion_model.hpp"
#include "neat/population.hpp"

namespace dancevo::breeding {

struct VariantOptions {
  std::size_t candidates = 24;  // drawn per click
  // Whether a whole-body click also draws candidates that change one region
  // (candidates_of); none: the motion model's (regions_of).
  std::optional<bool> regions = std::nullopt;
  // Candidates farther from the parent than this quantile of the candidates'
  // distances are not shown; none: the motion model's (reach_quantile_of).
  std::optional<double> reach_quantile;
  double fps = 30.0;  // the clips' frame rate for the distances
};

// How many of the candidates may be shown, so that the shown four stay within
// the calibrated bands of their power (neat/NEAT.md, "Mutation power"; README.md
// measures it): every one (1) for `musical` dancers; for `paper` dancers, whose
// plain mutants already sit near the top of the band at the default power (the
// same weight step moves them about a third more), the nearest 70% (0.7).
double reach_quantile_of(const motion::Motion& motion) noexcept;

// The candidates a click draws. A click of chosen parts (`outputs` not empty):
// every candidate changes those parts at `power`. A whole-body click with
// `regions`: the candidates take turns at changing the whole body at `power`
// and at accenting one region (torso and head, the arms, the legs): its
// weights a little everywhere (kRegionWholeBodyShare of the power, weights
// only), then the region at kRegionPowerFactor times the power (at most 1).
// Two variants accenting different regions differ in each region by about
// what its accent changed, which whole-body mutants of the same distance to
// the parent never do (the dance is not linear in the weights), so the four
// that differ most are found among them; the little change everywhere keeps
// every joint of a variant its own over a whole song (the five must still
// dance differently: issue 11's variety). README.md ("Variants worth looking
// at") has the figures of the factors tried.
constexpr double kRegionPowerFactor = 1.7;
constexpr double kRegionWholeBodyShare = 0.5;
std::vector<neat::Population::Candidate> candidates_of(double power,
                                                       std::span<const std::size_t> outputs,
                                                       std::size_t count, bool regions);

// Whether a whole-body click of `motion` draws region candidates: `musical`
// dancers do; `paper` dancers, whose plain mutants already sit near the top of
// the power's band, do not (their region candidates would be left out by the
// reach quantile, and at full power the shown four fell below the band).
bool regions_of(const motion::Motion& motion) noexcept;

// The choice above on a distance matrix of the parent (row and column 0) and
// the candidates (1..n): returns `count` distinct candidate indices (0-based,
// into the candidates), ascending. Throws std::invalid_argument for a matrix
// that is not square, a quantile outside [0, 1] or fewer candidates than `count`.
std::vector<std::size_t> most_different_variants(std::span<const double> distances,
                                                 std::size_t size, std::size_t count,
                                                 double reach_quantile);

// A mutate of `pick` at `power` that shows the four variants worth looking at
// on `clips` (measure::cut_clips of the song the population dances to) with
// `motion`; `outputs` empty for the whole body, else a parts-mutation
// (neat::Population::mutate). Draws from the population's generator, so the
// same seed, calls and song give the same population. Throws as
// Population::mutate_choosing, and std::invalid_argument for no clips or
// clips of another kind of song.
const neat::Generation& mutate_worth_looking(neat::Population& population, std::size_t pick,
                                             double power, std::span<const std::size_t> outputs,
                                             std::span<const measure::Clip> clips,
                                             const motion::Motion& motion,
                                             const VariantOptions& options = {});

// The clips a population's choice is made on: measure::cut_clips of the song,
// or the whole song as one clip when it is shorter than the clips.
std::vector<measure::Clip> choice_clips(const InputMatrix& inputs, const Rhythm& rhythm);

}  // namespace dancevo::breeding
