#pragma once
// NEAT's compatibility distance between two genomes, the basis of speciation.
#include "neat/genome.hpp"
#include "neat/parameters.hpp"

namespace dancevo::neat {

struct GeneAlignment {
  std::size_t matching = 0;
  std::size_t disjoint = 0;             // unmatched, inside the other genome's innovation range
  std::size_t excess = 0;               // unmatched, beyond the other genome's last innovation
  double mean_weight_difference = 0.0;  // over matching genes, 0 when none match
};

GeneAlignment align_genes(const Genome& a, const Genome& b);

// delta = c1 E / N + c2 D / N + c3 W, N the larger gene count (1 when both
// genomes have fewer than small_genome_genes genes). Symmetric; 0 for a genome
// and itself.
double compatibility_distance(const Genome& a, const Genome& b,
                              const CompatibilityParameters& parameters);

}  // namespace dancevo::neat
