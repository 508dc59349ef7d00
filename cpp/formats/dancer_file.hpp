#pragma once
// Dancer files: one dancer that can move between sessions, songs and tools.
// The format is documented in FILE_FORMATS.md.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_matrix.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/motion_model.hpp"
#include "neat/genome.hpp"
#include "neat/population.hpp"

namespace dancevo::formats {

inline constexpr std::string_view kDancerFormat = "dance-evolution/dancer";
// The newest version this code reads and writes: 2 adds "motion" (version 1
// files dance the paper model, as they were bred to).
inline constexpr int kDancerVersion = 2;

struct DancerMetadata {
  std::string name;
  std::string created;                 // ISO 8601 UTC, see timestamp.hpp
  std::vector<neat::SlotRef> parents;  // in the population the dancer was bred in (0-based slots)
  friend bool operator==(const DancerMetadata&, const DancerMetadata&) = default;
};

struct DancerFile {
  InputKind kind = InputKind::audio;
  // What the audio layer needs to hear as this dancer was bred to (preset name
  // and parameters). Stored and returned untouched; must be a JSON object.
  nlohmann::json hearing = nlohmann::json::object();
  neat::Genome genome;
  std::string channel_map{motion::kDefaultChannelMapName};  // the body its outputs drive
  motion::Motion motion{};                                  // how its outputs move that body
  DancerMetadata metadata;
  friend bool operator==(const DancerFile&, const DancerFile&) = default;
};

// The file's text (JSON, one gene per line). Throws std::invalid_argument when the
// dancer would not read back (bad genome, wrong input count, hearing not an
// object): a file is only ever written if it is valid.
std::string format_dancer(const DancerFile& dancer);

// Reads a dancer from text; `file` names the source in errors. Throws
// InputError "file: problem" for anything FILE_FORMATS.md does not allow.
DancerFile parse_dancer(std::string_view text, const std::filesystem::path& file = "<memory>");

DancerFile read_dancer_file(const std::filesystem::path& file);
// Atomic: on failure the old file is left as it was.
void write_dancer_file(const std::filesystem::path& file, const DancerFile& dancer);

// A dancer of the population's current generation (slot 0-based), stamped now.
DancerFile extract_dancer(const neat::Population& population, std::size_t slot, std::string name,
                          nlohmann::json hearing = nlohmann::json::object(),
                          const motion::Motion& motion = motion::Motion{});

}  // namespace dancevo::formats
