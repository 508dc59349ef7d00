#include "breeding/fits.hpp"

#include "common/errors.hpp"
#include "formats/input_kinds.hpp"

namespace dancevo::breeding {

namespace {

std::string kind_name(InputKind kind) { return std::string(formats::input_kind_name(kind)); }

std::string a_song_of(InputKind kind) {
  return kind == InputKind::audio ? "an audio song" : "a MIDI song";
}

std::string counts(const neat::GenomeShape& shape) {
  return std::to_string(shape.inputs) + " and " + std::to_string(shape.outputs);
}

// "the musical model, grounded", "the paper model", "the musical model with other parameters".
std::string motion_words(const motion::Motion& m, const motion::Motion* other = nullptr) {
  std::string words = "the " + std::string(motion::motion_model_name(m.model)) + " model";
  if (other && other->model == m.model && other->musical != m.musical)
    words += " with other parameters";
  if (m.grounded) words += ", grounded";
  return words;
}

}  // namespace

FitTarget standard_dancer(InputKind kind) {
  const neat::GenomeShape shape = formats::dancer_shape(kind);
  const std::string dancers = kind_name(kind) + " dancers";
  return {kind, shape, dancers + " hear " + kind_name(kind) + " songs",
          dancers + " have " + counts(shape)};
}

FitTarget population_dancers(const neat::Population& population) {
  return {population.kind(), population.shape(),
          "the population hears " + kind_name(population.kind()) + " songs",
          "the population's dancers have " + counts(population.shape())};
}

FitTarget population_dancers(const formats::PopulationFile& population) {
  FitTarget target = population_dancers(population.population);
  target.motion = population.motion;
  target.moves = "the population's dancers move with " + motion_words(population.motion);
  return target;
}

FitTarget first_founder(const formats::DancerFile& first, const std::filesystem::path& file) {
  const std::string dancer = "dancer 1 (" + file.string() + ")";
  const neat::GenomeShape shape = first.genome.shape();
  return {first.kind,
          shape,
          dancer + " hears " + kind_name(first.kind) + " songs",
          dancer + " has " + counts(shape),
          first.motion,
          dancer + " moves with " + motion_words(first.motion)};
}

FitTarget song_of_kind(InputKind kind, const std::filesystem::path& song) {
  FitTarget target = standard_dancer(kind);
  target.hears = song.string() + " is " + a_song_of(kind);
  return target;
}

void check_fits(const formats::DancerFile& dancer, const std::filesystem::path& file,
                const FitTarget& target) {
  if (dancer.kind != target.kind) {
    throw InputError(file,
                     "this dancer hears " + kind_name(dancer.kind) + " songs, but " + target.hears);
  }
  const neat::GenomeShape shape = dancer.genome.shape();
  if (shape != target.shape) {
    throw InputError(file, "this dancer has " + std::to_string(shape.inputs) + " inputs and " +
                               std::to_string(shape.outputs) + " outputs, but " + target.has +
                               " (it was made for another body or another kind of song)");
  }
  if (target.motion && dancer.motion != *target.motion) {
    throw InputError(
        file, "this dancer moves with " + motion_words(dancer.motion, &*target.motion) + ", but " +
                  target.moves + " (start a new population from it to keep its dance)");
  }
}

void check_song(const neat::Population& population, InputKind song_kind,
                const std::filesystem::path& song) {
  if (song_kind == population.kind()) return;
  throw InputError(song, "this is " + a_song_of(song_kind) + ", but the dancers hear " +
                             kind_name(population.kind()) + " songs");
}

formats::DancerFile read_dancer(const DancerText& dancer, const std::optional<FitTarget>& target) {
  formats::DancerFile read = formats::parse_dancer(dancer.text, dancer.name);
  check_fits(read, dancer.name, target ? *target : standard_dancer(read.kind));
  return read;
}

}  // namespace dancevo::breeding
