#include "measure/mutation_distance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "motion/builtin_channel_maps.hpp"
#include "neat/random.hpp"

namespace dancevo::measure {

namespace {

void check_same_shape(const ClipDances& a, const ClipDances& b) {
  bool same = a.size() == b.size();
  for (std::size_t c = 0; same && c < a.size(); ++c)
    same = a[c].frames == b[c].frames && a[c].channels == b[c].channels;
  if (!same) throw std::invalid_argument("clip_difference: the dances have different shapes");
}

double mean_pairwise(const std::vector<ClipDances>& dances) {
  double sum = 0.0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < dances.size(); ++i)
    for (std::size_t j = i + 1; j < dances.size(); ++j, ++pairs)
      sum += clip_difference(dances[i], dances[j]);
  return sum / static_cast<double>(pairs);
}

}  // namespace

ClipDances dance_clips(dance::Choreographer& choreographer, const neat::Genome& dancer,
                       std::span<const Clip> clips, const motion::Motion& motion, double fps) {
  ClipDances dances;
  dances.reserve(clips.size());
  const neat::Network network(dancer);  // built once for every clip
  for (const Clip& clip : clips)
    dances.push_back(choreographer.perform(network, clip.inputs, clip.rhythm, motion, fps));
  return dances;
}

double clip_difference(const ClipDances& a, const ClipDances& b) {
  check_same_shape(a, b);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    for (std::size_t k = 0; k < a[c].degrees.size(); ++k)
      sum += std::abs(a[c].degrees[k] - b[c].degrees[k]);
    count += a[c].degrees.size();
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

double clip_difference(const ClipDances& a, const ClipDances& b,
                       std::span<const std::size_t> channels) {
  check_same_shape(a, b);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    const std::size_t width = a[c].channels;
    for (const std::size_t channel : channels)
      if (channel >= width)
        throw std::invalid_argument("clip_difference: channel " + std::to_string(channel) +
                                    " is out of range");
    for (std::size_t f = 0; f < a[c].frames; ++f)
      for (const std::size_t channel : channels)
        sum += std::abs(a[c].degrees[f * width + channel] - b[c].degrees[f * width + channel]);
    count += a[c].frames * channels.size();
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

MutationMeasure measure_mutation(const neat::Population& population, std::span<const Clip> clips,
                                 const motion::Motion& motion, double power,
                                 const MutationMeasureOptions& options) {
  if (!(power >= 0.0 && power <= 1.0))
    throw std::invalid_argument("mutation power must be between 0 and 1");
  if (options.rounds == 0) throw std::invalid_argument("at least one round of mutations is needed");
  if (options.unrelated_dancers < 2)
    throw std::invalid_argument("at least two unrelated dancers are needed");
  if (clips.empty()) throw std::invalid_argument("at least one clip is needed");
  if (clips.front().inputs.channels() != population.shape().inputs)
    throw std::invalid_argument(
        "the population's dancers hear " + std::to_string(population.shape().inputs) +
        " inputs, the clips give " + std::to_string(clips.front().inputs.channels()));

  dance::Choreographer choreographer(motion::humanoid_34());
  MutationMeasure result;
  result.power = power;

  neat::Population breeder = population;
  const std::size_t from = breeder.current_index();
  std::vector<ClipDances> parents;
  for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot)
    parents.push_back(
        dance_clips(choreographer, breeder.dancer(slot).genome, clips, motion, options.fps));
  double variant_sum = 0.0;
  double sibling_sum = 0.0;
  for (std::size_t round = 0; round < options.rounds; ++round) {
    for (std::size_t pick = 0; pick < neat::kPopulationSize; ++pick) {
      breeder.go_to(from);
      const neat::Generation& children =
          options.breed ? options.breed(breeder, pick, power) : breeder.mutate(pick, power);
      std::vector<ClipDances> siblings;
      for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
        if (slot == pick) continue;
        siblings.push_back(
            dance_clips(choreographer, children.dancers[slot].genome, clips, motion, options.fps));
        variant_sum += clip_difference(parents[pick], siblings.back());
        ++result.variants;
      }
      sibling_sum += mean_pairwise(siblings);
    }
  }
  result.variant_difference = variant_sum / static_cast<double>(result.variants);
  result.sibling_difference =
      sibling_sum / static_cast<double>(options.rounds * neat::kPopulationSize);

  neat::Random random(options.unrelated_seed);
  std::vector<ClipDances> unrelated;
  for (std::size_t d = 0; d < options.unrelated_dancers; ++d)
    unrelated.push_back(
        dance_clips(choreographer,
                    neat::minimal_genome(population.shape(), random,
                                         population.parameters().initial_weight_range),
                    clips, motion, options.fps));
  result.unrelated_pairs = options.unrelated_dancers * (options.unrelated_dancers - 1) / 2;
  result.unrelated_difference = mean_pairwise(unrelated);
  result.ratio = result.unrelated_difference > 0.0
                     ? result.variant_difference / result.unrelated_difference
                     : std::nan("");
  return result;
}

}  // namespace dancevo::measure
