#pragma once
// NeatParameters as JSON, for population files: every field is written and
// every field is required when reading (FILE_FORMATS.md lists them).
#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "neat/parameters.hpp"

namespace dancevo::formats {

nlohmann::ordered_json parameters_to_json(const neat::NeatParameters& parameters);
neat::NeatParameters parameters_from_json(const JsonReader& reader);

}  // namespace dancevo::formats
