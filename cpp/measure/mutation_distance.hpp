#pragma once
// How far a mutation moves a dancer, as an animator sees it: the clip measure
// behind the mutation power's calibration (NEAT.md, "Mutation power"), which
// `dancevo eval-mutation` prints.
//
// Each dancer dances the clips of a song (clips.hpp: eight 3-second clips, each
// from the rest pose and a reset network). The difference of two dancers is the
// mean absolute joint-angle difference over every clip, frame and channel, in
// degrees. The measure at a power is
//
//   ratio = mean difference between a variant and its parent
//           / mean difference between unrelated dancers,
//
// the variants made by the population's own mutate() (its generator, its
// parameters) from each dancer of its current generation in turn, and the
// unrelated dancers fresh random dancers of the population's shape and initial
// weight range. 0 is a copy; 1 is as different as a new random dancer.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dance/choreographer.hpp"
#include "measure/clips.hpp"
#include "motion/motion_model.hpp"
#include "motion/perform.hpp"
#include "neat/genome.hpp"
#include "neat/population.hpp"

namespace dancevo::measure {

// One dancer's dance of each clip, in clip order.
using ClipDances = std::vector<motion::Performance>;

ClipDances dance_clips(dance::Choreographer& choreographer, const neat::Genome& dancer,
                       std::span<const Clip> clips, const motion::Motion& motion, double fps);

// The mean absolute angle difference over every clip, frame and channel, in
// degrees; with `channels` given, over those channels only. Throws
// std::invalid_argument when the dances differ in shape or a channel is out of range.
double clip_difference(const ClipDances& a, const ClipDances& b);
double clip_difference(const ClipDances& a, const ClipDances& b,
                       std::span<const std::size_t> channels);

struct MutationMeasureOptions {
  // Each round mutates every dancer of the current generation once (four
  // variants each): 4 rounds give 80 variant-parent pairs.
  std::size_t rounds = 4;
  // Unrelated dancers, compared in every pair (12 give 66 pairs), drawn from
  // their own generator so the baseline is the same at every power.
  std::size_t unrelated_dancers = 12;
  std::uint64_t unrelated_seed = 1;
  double fps = 30.0;
  // How the variants are bred (the population given is the measure's copy);
  // empty: the population's own plain mutate(pick, power). The command line
  // passes breeding::mutate_worth_looking here to measure what a click shows.
  std::function<const neat::Generation&(neat::Population&, std::size_t pick, double power)> breed;
};

struct MutationMeasure {
  double power = 0.0;
  double variant_difference = 0.0;    // degrees, mean over variant-parent pairs
  double unrelated_difference = 0.0;  // degrees, mean over pairs of unrelated dancers
  double ratio = 0.0;                 // variant_difference / unrelated_difference
  // How much the four variants of one click differ from each other: the mean
  // over the six pairs of each click, then over the clicks (degrees).
  double sibling_difference = 0.0;
  std::size_t variants = 0;
  std::size_t unrelated_pairs = 0;
};

// The measure at `power` (breeding a copy of `population`; the caller's is
// untouched). Throws std::invalid_argument for a power outside [0, 1], no
// rounds, fewer than two unrelated dancers, no clips or clips the population
// does not hear.
MutationMeasure measure_mutation(const neat::Population& population, std::span<const Clip> clips,
                                 const motion::Motion& motion, double power,
                                 const MutationMeasureOptions& options = {});

}  // namespace dancevo::measure
