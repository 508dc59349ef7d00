#include "breeding/summary.hpp"

#include "motion/body_parts.hpp"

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

std::vector<GenerationSummary> lineage(const neat::Population& population,
                                       const motion::ChannelMap& map) {
  std::vector<GenerationSummary> tree;
  tree.reserve(population.generation_count());
  for (const neat::Generation& g : population.generations()) {
    tree.push_back(
        {g.parent, g.breeding, g.pick, g.power, motion::part_names(map, g.outputs), g.outputs, {}});
    // Parents come before their children, so the parent's entry exists.
    if (g.parent) tree[*g.parent].children.push_back(tree.size() - 1);
  }
  return tree;
}

}  // namespace dancevo::breeding
