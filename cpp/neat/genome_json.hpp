#pragma once
// A genome as JSON, shared by dancer and population files (FILE_FORMATS.md):
//   {"nodes": [{"id": 0, "kind": "input"}, ...],
//    "connections": [{"innovation": 0, "source": 0, "target": 17,
//                     "weight": 0.25, "enabled": true}, ...]}
// Weights are written in the shortest form that reads back to the same double,
// so a round trip is bit-exact.
#include <nlohmann/json.hpp>

#include "neat/genome.hpp"
#include "neat/json_reader.hpp"

namespace dancevo::neat {

nlohmann::ordered_json genome_to_json(const Genome& genome);

// Reads and checks a genome (every rule of find_genome_problem); genes may be
// listed in any order. Throws InputError naming the place and the problem.
Genome genome_from_json(const JsonReader& reader);

}  // namespace dancevo::neat
