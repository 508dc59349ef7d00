#include "breeding/mutate.hpp"

#include <vector>

#include "breeding/variants.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::breeding {

const neat::Generation& mutate(formats::PopulationFile& file, const MutateRequest& request) {
  neat::Population& population = file.population;
  const double power = request.power.value_or(population.parameters().mutation.power);
  const std::vector<std::size_t> outputs =
      request.parts ? motion::part_channels(motion::humanoid_34(), *request.parts)
                    : std::vector<std::size_t>{};
  if (request.song) {
    const auto clips = choice_clips(request.song->inputs, request.song->rhythm);
    return mutate_worth_looking(population, request.pick, power, outputs, clips, file.motion);
  }
  return request.parts ? population.mutate(request.pick, power, outputs)
                       : population.mutate(request.pick, power);
}

}  // namespace dancevo::breeding
