#pragma once
// The hearing settings as the JSON object that dancer and population files
// carry ("hearing"), so a dancer keeps hearing the way it was bred on the next
// song. Every field is written; a reader accepts a missing field as the
// preset's value, so newer presets stay readable by name.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "audio/hearing_params.hpp"

namespace dancevo::song {

nlohmann::json hearing_to_json(const audio::HearingParams& params);

// Throws InputError naming `file` and the field for a wrong type, an unknown
// name or a value out of range.
audio::HearingParams hearing_from_json(const nlohmann::json& object,
                                       const std::filesystem::path& file);

}  // namespace dancevo::song
