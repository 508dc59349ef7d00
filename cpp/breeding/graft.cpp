#include "breeding/graft.hpp"

#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::breeding {

const neat::Generation& graft(formats::PopulationFile& file, std::size_t pick,
                              const std::string& parts) {
  // The dancers' 34 outputs drive the humanoid's channels in its order, in every
  // population file: the parts are that map's.
  return file.population.graft(pick, motion::part_channels(motion::humanoid_34(), parts));
}

}  // namespace dancevo::breeding
