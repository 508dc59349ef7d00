#pragma once
// Whether a dancer can join a population or dance to a song: the one check that
// the command line, the Python module and (through it) the add-on make. A dancer
// fits when it hears the same kind of song (audio or MIDI) and has the same
// input and output counts as what it is compared with; otherwise an InputError
// names the dancer's file and says both sides.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "common/input_matrix.hpp"
#include "formats/dancer_file.hpp"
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
};

// A dancer of `kind` as new populations make them (formats::dancer_shape).
FitTarget standard_dancer(InputKind kind);
// The dancers of a population.
FitTarget population_dancers(const neat::Population& population);
// The first dancer of a new population, read from `file` ("dancer 1" in errors).
FitTarget first_founder(const formats::DancerFile& first, const std::filesystem::path& file);
// A song of `kind` read from `song`: a dancer dances to the kind of song it hears.
FitTarget song_of_kind(InputKind kind, const std::filesystem::path& song);

// Throws InputError(file, ...) when `dancer` hears another kind of song or has
// other input or output counts than `target`.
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
