#pragma once
// One dancer into a population and out of it, as dancer files carry them
// between sessions and songs.
#include <cstddef>
#include <string>

#include "breeding/fits.hpp"
#include "formats/dancer_file.hpp"
#include "formats/population_file.hpp"

namespace dancevo::breeding {

// A saved dancer into `slot` (0-based) as a new generation, the other four kept
// (neat::Population::load). It must read as a dancer file and fit the
// population (check_fits): InputError names dancer.name. std::out_of_range for
// a slot outside 0..4.
void load_dancer(formats::PopulationFile& population, std::size_t slot, const DancerText& dancer);

// Dancer `slot` (0-based) of the current generation as a dancer file named
// `name`, stamped now, hearing as the population does.
formats::DancerFile dancer_file_of(const formats::PopulationFile& population, std::size_t slot,
                                   std::string name);

}  // namespace dancevo::breeding
