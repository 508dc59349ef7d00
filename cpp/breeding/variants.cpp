#include "breeding/variants.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/parallel.hpp"
#include "dance/choreographer.hpp"
#include "measure/mutation_distance.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::breeding {

namespace {

// The q quantile of `values` (linear between order statistics).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double place = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(place));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (place - static_cast<double>(below)) * (values[above] - values[below]);
}

}  // namespace

std::vector<std::size_t> most_different_variants(std::span<const double> distances,
                                                 std::size_t size, std::size_t count,
                                                 double reach_quantile) {
  if (size == 0 || distances.size() != size * size)
    throw std::invalid_argument("most_different_variants: the distances must be a square matrix");
  if (!(reach_quantile >= 0.0 && reach_quantile <= 1.0))
    throw std::invalid_argument(
        "most_different_variants: the reach quantile must be between 0 and 1");
  const std::size_t candidates = size - 1;
  if (candidates < count || count == 0)
    throw std::invalid_argument("most_different_variants: " + std::to_string(candidates) +
                                " candidates cannot give " + std::to_string(count));
  // Row and column 0 is the parent; candidate c is row c + 1.
  const auto at = [&](std::size_t i, std::size_t j) { return distances[i * size + j]; };
  std::vector<double> to_parent(candidates);
  for (std::size_t c = 0; c < candidates; ++c) to_parent[c] = at(0, c + 1);
  const double reach = quantile(to_parent, reach_quantile);
  std::vector<std::size_t> eligible;
  for (std::size_t c = 0; c < candidates; ++c)
    if (to_parent[c] > 0.0 && to_parent[c] <= reach) eligible.push_back(c);
  if (eligible.size() < count) {
    eligible.resize(candidates);
    for (std::size_t c = 0; c < candidates; ++c) eligible[c] = c;
  }

  // Every `count`-set of the eligible, in lexicographic order, with the sum of
  // its pairs (and their distances to the parent) grown one member at a time.
  std::vector<std::size_t> set(count), best;
  double best_sum = -1.0;
  const auto grow = [&](auto& self, std::size_t depth, std::size_t from, double sum) -> void {
    if (depth == count) {
      if (sum > best_sum) best_sum = sum, best = set;
      return;
    }
    for (std::size_t e = from; e + (count - depth) <= eligible.size(); ++e) {
      const std::size_t c = eligible[e];
      double added = to_parent[c];
      for (std::size_t k = 0; k < depth; ++k) added += at(set[k] + 1, c + 1);
      set[depth] = c;
      self(self, depth + 1, e + 1, sum + added);
    }
  };
  grow(grow, 0, 0, 0.0);
  return best;
}

std::vector<neat::Population::Candidate> candidates_of(double power,
                                                       std::span<const std::size_t> outputs,
                                                       std::size_t count, bool regions) {
  std::vector<neat::Population::Candidate> candidates(
      count, {std::vector<std::size_t>(outputs.begin(), outputs.end()), power});
  if (!outputs.empty() || !regions) return candidates;
  const motion::ChannelMap& map = motion::humanoid_34();
  const std::vector<std::size_t> region[] = {motion::part_channels(map, "torso,head"),
                                             motion::part_channels(map, "arms"),
                                             motion::part_channels(map, "legs")};
  const double stronger = std::min(1.0, kRegionPowerFactor * power);
  const double around = kRegionWholeBodyShare * power;
  // In turns (whole, torso and head, arms, legs, whole, ...), so that any
  // count draws about as many of each.
  for (std::size_t c = 0; c < count; ++c)
    if (const std::size_t turn = c % 4; turn > 0)
      candidates[c] = {region[turn - 1], stronger, around};
  return candidates;
}

bool regions_of(const motion::Motion& motion) noexcept {
  return motion.model == motion::MotionModel::musical;
}

double reach_quantile_of(const motion::Motion& motion) noexcept {
  return motion.model == motion::MotionModel::paper ? 0.7 : 1.0;
}

std::vector<measure::Clip> choice_clips(const InputMatrix& inputs, const Rhythm& rhythm) {
  if (inputs.seconds() >= measure::kClipSeconds) return measure::cut_clips(inputs, rhythm);
  return measure::cut_clips(inputs, rhythm, 1, inputs.seconds());
}

const neat::Generation& mutate_worth_looking(neat::Population& population, std::size_t pick,
                                             double power, std::span<const std::size_t> outputs,
                                             std::span<const measure::Clip> clips,
                                             const motion::Motion& motion,
                                             const VariantOptions& options) {
  if (clips.empty()) throw std::invalid_argument("the variants are chosen on at least one clip");
  if (clips.front().inputs.kind != population.kind() ||
      clips.front().inputs.channels() != population.shape().inputs)
    throw std::invalid_argument("the clips are of another kind of song than the population hears");
  const auto choose = [&](const neat::Genome& parent, std::span<const neat::Genome> candidates) {
    // The parent and every candidate dance the clips, spread over the cores
    // (each job its own choreographer: it keeps buffers), then every pair's
    // distance, a row of pairs a job.
    const std::size_t size = candidates.size() + 1;
    std::vector<measure::ClipDances> dances(size);
    for_each_in_parallel(size, [&](std::size_t i) {
      dance::Choreographer choreographer(motion::humanoid_34());
      dances[i] = measure::dance_clips(choreographer, i == 0 ? parent : candidates[i - 1], clips,
                                       motion, options.fps);
    });
    std::vector<double> distances(size * size, 0.0);
    for_each_in_parallel(size, [&](std::size_t i) {
      for (std::size_t j = i + 1; j < size; ++j)
        distances[i * size + j] = distances[j * size + i] =
            measure::clip_difference(dances[i], dances[j]);
    });
    return most_different_variants(distances, size, neat::kPopulationSize - 1,
                                   options.reach_quantile.value_or(reach_quantile_of(motion)));
  };
  const auto candidates = candidates_of(power, outputs, options.candidates,
                                        options.regions.value_or(regions_of(motion)));
  return population.mutate_choosing(pick, power, candidates, choose);
}

}  // namespace dancevo::breeding
