#include "neat/crossover.hpp"

#include <stdexcept>

namespace dancevo::neat {

Genome crossover(const Genome& chosen, const Genome& other, Random& random,
                 const CrossoverParameters& parameters) {
  if (chosen.shape() != other.shape()) {
    throw std::invalid_argument("crossover needs parents with the same inputs and outputs");
  }
  Genome child;
  child.nodes = chosen.nodes;
  child.connections.reserve(chosen.connections.size());
  auto theirs = other.connections.begin();
  for (const auto& mine : chosen.connections) {
    while (theirs != other.connections.end() && theirs->innovation < mine.innovation) ++theirs;
    if (theirs == other.connections.end() || theirs->innovation != mine.innovation) {
      child.connections.push_back(mine);  // disjoint or excess: the chosen parent's
      continue;
    }
    ConnectionGene gene = random.chance(0.5) ? mine : *theirs;
    if (mine.enabled != theirs->enabled) {
      gene.enabled = !random.chance(parameters.disabled_gene_stays_disabled);
    }
    child.connections.push_back(gene);
  }
  return child;
}

}  // namespace dancevo::neat
