#include "breeding/summary.hpp"

namespace dancevo::breeding {

std::array<DancerSummary, neat::kPopulationSize> summarize(const neat::Population& population) {
  std::array<DancerSummary, neat::kPopulationSize> dancers;
  for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
    const neat::Dancer& dancer = population.dancer(slot);
    dancers[slot] = {dancer.genome.nodes.size(), dancer.genome.connections.size(),
                     dancer.genome.enabled_connection_count(), dancer.parents};
  }
  return dancers;
}

}  // namespace dancevo::breeding
