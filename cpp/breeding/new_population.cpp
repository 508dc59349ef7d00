#include "breeding/new_population.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/json_reader.hpp"
#include "formats/input_kinds.hpp"
#include "song/hearing_json.hpp"

namespace dancevo::breeding {

namespace {

void check_founder_count(std::size_t count) {
  if (count == 0 || count > neat::kPopulationSize) {
    throw std::invalid_argument("a population starts from 1 to " +
                                std::to_string(neat::kPopulationSize) + " dancers, not " +
                                std::to_string(count));
  }
}

}  // namespace

formats::PopulationFile new_population(const NewPopulation& settings) {
  formats::PopulationFile file{
      .population = neat::Population::random(settings.kind, formats::dancer_shape(settings.kind),
                                             settings.seed)};
  if (settings.kind == InputKind::audio) {
    audio::validate(settings.hearing);
    file.hearing = song::hearing_to_json(settings.hearing);
  }
  if (const auto problem = motion::find_musical_problem(settings.motion.musical))
    throw std::invalid_argument("musical motion: " + *problem);
  file.motion = settings.motion;
  return file;
}

formats::PopulationFile population_from_dancers(std::span<const DancerText> dancers,
                                                std::uint64_t seed) {
  check_founder_count(dancers.size());
  std::vector<neat::Genome> genomes;
  std::optional<formats::DancerFile> first;
  std::optional<FitTarget> like_the_first;
  for (const DancerText& dancer : dancers) {
    formats::DancerFile founder = read_dancer(dancer, like_the_first);
    genomes.push_back(founder.genome);
    if (!first) {
      like_the_first = first_founder(founder, dancer.name);
      first = std::move(founder);
    }
  }
  // Every founder fits the first, so the population checks nothing that could
  // fail without naming a file.
  formats::PopulationFile file{.population = neat::Population::from_founders(
                                   first->kind, first->genome.shape(), genomes, seed)};
  // The founders keep dancing as they were bred to: the first one's settings.
  file.hearing = first->hearing;
  file.motion = first->motion;
  return file;
}

formats::PopulationFile population_from_dancer_files(std::span<const std::filesystem::path> files,
                                                     std::uint64_t seed) {
  check_founder_count(files.size());
  std::vector<std::string> texts;
  for (const auto& file : files) texts.push_back(read_text_file(file));
  std::vector<DancerText> dancers;
  for (std::size_t i = 0; i < files.size(); ++i) dancers.push_back({texts[i], files[i]});
  return population_from_dancers(dancers, seed);
}

}  // namespace dancevo::breeding
