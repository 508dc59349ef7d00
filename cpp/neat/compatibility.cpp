#include "neat/compatibility.hpp"

#include <algorithm>
#include <cmath>

namespace dancevo::neat {

GeneAlignment align_genes(const Genome& a, const Genome& b) {
  GeneAlignment result;
  const auto& x = a.connections;
  const auto& y = b.connections;
  double weight_difference = 0.0;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < x.size() && j < y.size()) {
    if (x[i].innovation == y[j].innovation) {
      ++result.matching;
      weight_difference += std::abs(x[i].weight - y[j].weight);
      ++i;
      ++j;
    } else if (x[i].innovation < y[j].innovation) {
      ++result.disjoint;
      ++i;
    } else {
      ++result.disjoint;
      ++j;
    }
  }
  result.excess = (x.size() - i) + (y.size() - j);
  if (result.matching > 0) {
    result.mean_weight_difference = weight_difference / static_cast<double>(result.matching);
  }
  return result;
}

double compatibility_distance(const Genome& a, const Genome& b, const CompatibilityParameters& p) {
  const GeneAlignment alignment = align_genes(a, b);
  const std::size_t larger = std::max(a.connections.size(), b.connections.size());
  const double n = larger < p.small_genome_genes ? 1.0 : static_cast<double>(larger);
  return p.excess_coefficient * static_cast<double>(alignment.excess) / n +
         p.disjoint_coefficient * static_cast<double>(alignment.disjoint) / n +
         p.weight_coefficient * alignment.mean_weight_difference;
}

}  // namespace dancevo::neat
