#pragma once
// NeatParameters as JSON, for population files: every field is written and
// every field is required when reading (FILE_FORMATS.md lists them).
#include <nlohmann/json.hpp>

#include "neat/json_reader.hpp"
#include "neat/parameters.hpp"

namespace dancevo::neat {

nlohmann::ordered_json parameters_to_json(const NeatParameters& parameters);
NeatParameters parameters_from_json(const JsonReader& reader);

}  // namespace dancevo::neat
