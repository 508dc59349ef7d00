#pragma once
// How a dancer moves (motion::Motion) as JSON, in dancer files from version 2
// and population files from version 3:
//
//   "motion": {"model": "paper", "grounded": false}
//   "motion": {"model": "musical", "grounded": true, "musical": {"phase_per_beat": 3.14..., ...}}
//
// The musical model's parameters are all written and all required (every
// field of motion::musical_parameter_fields, in its range), so that a saved
// dance never changes when a default does. Files without "motion" (older
// versions) dance `paper`, not grounded: exactly as they always did.
#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "motion/motion_model.hpp"

namespace dancevo::formats {

nlohmann::ordered_json motion_to_json(const motion::Motion& motion);
motion::Motion motion_from_json(const JsonReader& reader);

// What files made before the motion field dance with.
inline motion::Motion legacy_motion() { return motion::Motion{}; }

}  // namespace dancevo::formats
