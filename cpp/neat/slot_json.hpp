#pragma once
// Lineage references {"generation": g, "slot": s} in JSON (0-based slot).
#include <vector>

#include <nlohmann/json.hpp>

#include "neat/json_reader.hpp"
#include "neat/population.hpp"

namespace dancevo::neat {

nlohmann::ordered_json slots_to_json(const std::vector<SlotRef>& slots);
std::vector<SlotRef> slots_from_json(const JsonReader& reader);

}  // namespace dancevo::neat
