#pragma once
// Whether a dancer can join a population or dance to a song: the one check that
// the command line, the Python module and (through it) the add-on make. A dancer
// fits when it hears the same kind of song (audio or MIDI), has the same
// input and output counts and (where the target has dancers) moves with the
// same motion model as what it is compared with; otherwise an InputError names
// the dancer's file and says both sides.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "common/input_matrix.hpp"
#include "formats/dancer_file.hpp"
#include "formats/population_file.hpp"
#include "motion/motion_model.hpp"
#include "neat/genome.hpp"
#include "neat/population.hpp"

namespace dancevo::breeding {

// A dancer file's text and the name errors give it: its path, or what the
// caller calls it. A view: the text must outlive the call it is passed to.
struct DancerText {
  std::string_view text;
  std::filesystem::path name;
};

// What a dancer is compared with, and the words that name it in errors.
struct FitTarget {
  InputKind kind = InputKind::audio;
  neat::GenomeShape shape;
  // Ends "this dancer hears midi songs, but ...": "the population hears audio songs".
  std::string hears;
  // Ends "this dancer has 4 inputs and 20 outputs, but ...": "... dancers have 16 and 34".
  std::string has;
  // The motion the dancer must share (none for a standard dancer or a song), and
  // the end of "this dancer moves with the paper model, but ...": "the population's
  // dancers move with the musical model, grounded".
  std::optional<motion::Motion> motion{};
  std::string moves{};
};

// A dancer of `kind` as new populations make them (formats::dancer_shape).
FitTarget standard_dancer(InputKind kind);
// The dancers of a population (and, with its file, how they move).
FitTarget population_dancers(const neat::Population& population);
FitTarget population_dancers(const formats::PopulationFile& population);
// The first dancer of a new population, read from `file` ("dancer 1" in errors).
FitTarget first_founder(const formats::DancerFile& first, const std::filesystem::path& file);
// A song of `kind` read from `song`: a dancer dances to the kind of song it hears.
FitTarget song_of_kind(InputKind kind, const std::filesystem::path& song);

// Throws InputError(file, ...) when `dancer` hears another kind of song, has
// other input or output counts than `target`, or moves otherwise than it.
void check_fits(const formats::DancerFile& dancer, const std::filesystem::path& file,
                const FitTarget& target);

// A population dances to songs of the kind its dancers hear: InputError naming
// `song` ("this is a MIDI song, but the dancers hear audio songs") otherwise.
void check_song(const neat::Population& population, InputKind song_kind,
                const std::filesystem::path& song);

// Reads a dancer file's text (formats::parse_dancer) and checks that it fits
// `target`, or without one a standard dancer of its own kind. InputError names
// dancer.name.
formats::DancerFile read_dancer(const DancerText& dancer,
                                const std::optional<FitTarget>& target = std::nullopt);

}  // namespace dancevo::breeding
