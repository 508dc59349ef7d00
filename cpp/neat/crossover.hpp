#pragma once
// NEAT crossover: genes line up by innovation number.
#include "neat/genome.hpp"
#include "neat/parameters.hpp"
#include "neat/random.hpp"

namespace dancevo::neat {

// The child of `chosen` (the parent the user picked, treated as the fitter one)
// and `other`:
// - a matching gene (same innovation in both) comes from either parent with
//   equal chance (weight and enabled flag together);
// - disjoint and excess genes come from `chosen` only, so the child has exactly
//   the chosen parent's structure and node genes;
// - a matching gene disabled in exactly one parent is disabled with probability
//   disabled_gene_stays_disabled (75%), enabled otherwise; disabled in both, it
//   stays disabled. Hence crossover(g, g) == g.
// Throws std::invalid_argument when the parents' shapes differ.
Genome crossover(const Genome& chosen, const Genome& other, Random& random,
                 const CrossoverParameters& parameters);

}  // namespace dancevo::neat
