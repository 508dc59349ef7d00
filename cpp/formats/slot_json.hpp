#pragma once
// Lineage references {"generation": g, "slot": s} in JSON (0-based slot).
#include <vector>

#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "neat/population.hpp"

namespace dancevo::formats {

nlohmann::ordered_json slots_to_json(const std::vector<neat::SlotRef>& slots);
std::vector<neat::SlotRef> slots_from_json(const JsonReader& reader);

}  // namespace dancevo::formats
