#include "neat/speciation.hpp"

#include <algorithm>
#include <stdexcept>

#include "neat/compatibility.hpp"

namespace dancevo::neat {

std::vector<Species> speciate(std::span<const Genome> genomes, std::vector<Species> previous,
                              const CompatibilityParameters& parameters,
                              std::size_t& next_species_id) {
  std::vector<Species> species = std::move(previous);
  for (auto& s : species) s.members.clear();
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    auto home = std::find_if(species.begin(), species.end(), [&](const Species& s) {
      return compatibility_distance(genomes[g], s.representative, parameters) <
             parameters.threshold;
    });
    if (home == species.end()) {
      species.push_back({next_species_id++, genomes[g], {}});
      home = species.end() - 1;
    }
    home->members.push_back(g);
  }
  std::erase_if(species, [](const Species& s) { return s.members.empty(); });
  return species;
}

void choose_representatives(std::vector<Species>& species, std::span<const Genome> genomes,
                            Random& random) {
  for (auto& s : species) {
    if (s.members.empty()) continue;
    s.representative = genomes[s.members[random.below(s.members.size())]];
  }
}

std::vector<double> shared_fitness(std::span<const double> fitness,
                                   const std::vector<Species>& species) {
  std::vector<double> shared(fitness.begin(), fitness.end());
  for (const auto& s : species) {
    for (const std::size_t member : s.members) {
      if (member >= fitness.size()) throw std::out_of_range("species member outside the fitness");
      shared[member] = fitness[member] / static_cast<double>(s.members.size());
    }
  }
  return shared;
}

}  // namespace dancevo::neat
