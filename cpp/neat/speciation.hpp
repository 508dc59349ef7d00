#pragma once
// Speciation (paper section 3.3), for a later automatic mode: the interactive
// population of five does not use it.
#include <cstddef>
#include <span>
#include <vector>

#include "neat/genome.hpp"
#include "neat/parameters.hpp"
#include "neat/random.hpp"

namespace dancevo::neat {

struct Species {
  std::size_t id = 0;
  Genome representative;
  std::vector<std::size_t> members;  // indices into the speciated genomes
};

// Places each genome, in order, into the first species whose representative is
// within the compatibility threshold, or founds a new species (id from
// next_species_id, which is then advanced) with the genome as representative.
// `previous` keeps its ids and representatives; species left empty are
// dropped.
std::vector<Species> speciate(std::span<const Genome> genomes, std::vector<Species> previous,
                              const CompatibilityParameters& parameters,
                              std::size_t& next_species_id);

// As in the paper, the next generation compares against a random member of
// each species from this one.
void choose_representatives(std::vector<Species>& species, std::span<const Genome> genomes,
                            Random& random);

// Explicit fitness sharing: each genome's fitness divided by its species' size.
std::vector<double> shared_fitness(std::span<const double> fitness,
                                   const std::vector<Species>& species);

}  // namespace dancevo::neat
