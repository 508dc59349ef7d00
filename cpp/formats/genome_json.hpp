#pragma once
// A genome as JSON objects, one per gene, as dancer files (and population files
// of version 1) hold it; population files of version 2 use the compact tables
// of genome_table_json.hpp instead (FILE_FORMATS.md):
//   {"nodes": [{"id": 0, "kind": "input"}, ...],
//    "connections": [{"innovation": 0, "source": 0, "target": 17,
//                     "weight": 0.25, "enabled": true}, ...]}
// Weights are written in the shortest form that reads back to the same double,
// so a round trip is bit-exact.
#include <cstdint>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "neat/genome.hpp"

namespace dancevo::formats {

// The largest node id a file may use (one below NodeId's maximum, which the
// history could never hand out).
inline constexpr std::uint64_t kMaxNodeId = 0xFFFFFFFEu;

nlohmann::ordered_json genome_to_json(const neat::Genome& genome);

// The names files use for node kinds: "input", "bias", "hidden", "output".
std::string_view node_kind_name(neat::NodeKind kind);
// nullopt for a name that is none of them.
std::optional<neat::NodeKind> node_kind_from_name(std::string_view name);
// InputError unless the reader holds one of the names.
neat::NodeKind node_kind_from(const JsonReader& reader);

// Reads and checks a genome (every rule of find_genome_problem); genes may be
// listed in any order. Throws InputError naming the place and the problem.
neat::Genome genome_from_json(const JsonReader& reader);

}  // namespace dancevo::formats
