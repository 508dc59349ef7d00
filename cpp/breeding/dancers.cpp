#include "breeding/dancers.hpp"

#include <utility>

namespace dancevo::breeding {

void load_dancer(formats::PopulationFile& population, std::size_t slot, const DancerText& dancer) {
  const formats::DancerFile loaded = read_dancer(dancer, population_dancers(population));
  population.population.load(slot, loaded.genome);
}

formats::DancerFile dancer_file_of(const formats::PopulationFile& population, std::size_t slot,
                                   std::string name) {
  return formats::extract_dancer(population.population, slot, std::move(name), population.hearing,
                                 population.motion);
}

}  // namespace dancevo::breeding
