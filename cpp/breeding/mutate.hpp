#pragma once
// A mutate click as the command line and the add-on both make it: the power
// (the population's own by default), the body parts, and whether the four
// variants shown are chosen on the song (variants.hpp) or plain mutants.
#include <cstddef>
#include <optional>
#include <string>

#include "formats/population_file.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace dancevo::breeding {

struct MutateRequest {
  std::size_t pick = 0;               // 0-based
  std::optional<double> power;        // none: the population's mutation power
  std::optional<std::string> parts;   // e.g. "arms,legs" (motion/body_parts.hpp); none: all
  const song::Heard* song = nullptr;  // the song danced to: show the four variants worth
                                      // looking at; none: four plain mutants
};

// Breeds the new generation into `file` (it moves with the population's
// motion, file.motion) and returns it. Throws std::invalid_argument for an
// unknown part or a power outside [0, 1], std::out_of_range for a pick
// outside 0..4, std::invalid_argument for a song of another kind.
const neat::Generation& mutate(formats::PopulationFile& file, const MutateRequest& request);

}  // namespace dancevo::breeding
