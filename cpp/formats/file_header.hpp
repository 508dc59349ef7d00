#pragma once
// The part every file of ours starts with: {"format": ..., "version": ...,
// "inputs": {"kind": ..., "count": ...}}, checked the same way for dancer and
// population files.
#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/input_matrix.hpp"
#include "common/json_reader.hpp"

namespace dancevo::formats {

// Rejects another format string and a version newer than `newest_version`
// (or below 1). Returns the version.
int check_format(const JsonReader& root, std::string_view format, int newest_version);

struct InputsHeader {
  InputKind kind = InputKind::audio;
  std::size_t count = 0;
};

// "inputs": {"kind": "audio"|"midi", "count": 16|4}: the count must be the
// kind's standard count.
InputsHeader read_inputs(const JsonReader& root);
nlohmann::ordered_json inputs_to_json(InputKind kind, std::size_t count);

// The opaque objects the add-on stores in our files ("hearing", "song"): an
// object goes in as it is, null (what `= {}` makes of a nlohmann::json) as an
// empty object, anything else is std::invalid_argument.
nlohmann::json opaque_object(const nlohmann::json& value, const char* name);

}  // namespace dancevo::formats
