#pragma once
// Population files: everything needed to carry on breeding exactly where the
// user left off (all generations and their lineage, the innovation counters,
// the generator state, the parameters, the current generation) plus what the
// add-on keeps beside them. The format is documented in FILE_FORMATS.md.
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "formats/dancer_file.hpp"
#include "neat/population.hpp"

namespace dancevo::formats {

inline constexpr std::string_view kPopulationFormat = "dance-evolution/population";
// Version 2 stores genomes as tables (genome_table_json.hpp), version 3 adds
// "motion" (formats/motion_json.hpp), version 4 graft generations (breeding
// "graft" with their "outputs"); versions 1 (one object per gene) and 2 are
// still read, and dance the paper model as they always did; version 3 files
// read exactly as before (they hold no graft); version 5 names the outputs of
// parts-mutations too (a mutation of some body parts), and version 4 files
// read exactly as before (their mutations name none).
inline constexpr int kPopulationVersion = 5;

// How a generation was bred, as files name it ("random", "mutation", "graft", ...).
std::string_view breeding_name(neat::Breeding breeding) noexcept;

struct PopulationFile {
  neat::Population population;
  std::string channel_map{motion::kDefaultChannelMapName};
  // The hearing preset all dancers of this population hear with; opaque.
  nlohmann::json hearing = nlohmann::json::object();
  // Whatever the add-on keeps about the song; opaque, stored untouched.
  nlohmann::json song = nlohmann::json::object();
  // How all its dancers move (files before version 3: paper, not grounded).
  motion::Motion motion{};
};

// Version 4: genomes as tables, one gene per line, and each kept dancer as a
// reference to the genome it copies (FILE_FORMATS.md). Throws
// std::invalid_argument when the result would not read back.
std::string format_population(const PopulationFile& file);

// Reads versions 1 (genomes as objects), 2, 3 and 4. Throws InputError "file: problem".
PopulationFile parse_population(std::string_view text,
                                const std::filesystem::path& file = "<memory>");

PopulationFile read_population_file(const std::filesystem::path& file);
// Atomic: on failure the old file is left as it was.
void write_population_file(const std::filesystem::path& file, const PopulationFile& population);

}  // namespace dancevo::formats
