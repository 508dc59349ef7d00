#pragma once
// A graft click as the command line and the add-on both make it: the others
// take the picked dancer's body parts, named as files and the panel name them.
#include <cstddef>
#include <string>

#include "formats/population_file.hpp"
#include "neat/population.hpp"

namespace dancevo::breeding {

// Breeds the new generation into `file` and returns it. `parts`: e.g. "arms"
// or "head,leg.L" (motion/body_parts.hpp). Throws std::invalid_argument for an
// unknown part, std::out_of_range for a pick outside 0..4.
const neat::Generation& graft(formats::PopulationFile& file, std::size_t pick,
                              const std::string& parts);

}  // namespace dancevo::breeding
