#pragma once
// Starting a population: five random dancers from a seed, or one to five saved
// dancers and mutants of them. A population carries how its dancers dance
// (today: how they hear audio) beside them, in its file; a new one gets these
// settings from NewPopulation, one made from saved dancers from its first dancer.
#include <cstdint>
#include <filesystem>
#include <span>

#include "audio/hearing_params.hpp"
#include "breeding/fits.hpp"
#include "common/input_matrix.hpp"
#include "formats/population_file.hpp"
#include "motion/motion_model.hpp"

namespace dancevo::breeding {

// Everything a random population starts from. Settings of how the dancers
// dance belong here, beside `hearing`, so that callers name what they set.
struct NewPopulation {
  std::uint64_t seed = 0;             // the same seed gives the same dancers on any machine
  InputKind kind = InputKind::audio;  // the kind of song the dancers hear
  // How audio songs are heard; a MIDI population stores none (MIDI is heard as it is).
  audio::HearingParams hearing = audio::musical_preset();
  // How the dancers move: the musical model, grounded, unless asked otherwise.
  motion::Motion motion = motion::default_motion();
};

// Five random minimal dancers (neat::Population::random) of the kind's shape
// (formats::dancer_shape). Throws std::invalid_argument for hearing settings
// or musical motion parameters out of range.
formats::PopulationFile new_population(const NewPopulation& settings);

// 1 to 5 saved dancers as the first generation, mutants of them filling the free
// slots (neat::Population::from_founders, `seed` drawing the mutants). The first
// must be a standard dancer of its kind and every other one fit it (check_fits:
// the same kind of song, shape and motion); the population hears and moves as
// the first one does. InputError names the file at
// fault; std::invalid_argument for no dancers or more than five.
formats::PopulationFile population_from_dancers(std::span<const DancerText> dancers,
                                                std::uint64_t seed);

// The same from dancer files (InputError when one cannot be read).
formats::PopulationFile population_from_dancer_files(std::span<const std::filesystem::path> files,
                                                     std::uint64_t seed);

}  // namespace dancevo::breeding
