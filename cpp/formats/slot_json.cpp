#include "formats/slot_json.hpp"

namespace dancevo::formats {

nlohmann::ordered_json slots_to_json(const std::vector<neat::SlotRef>& slots) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& s : slots) list.push_back({{"generation", s.generation}, {"slot", s.slot}});
  return list;
}

std::vector<neat::SlotRef> slots_from_json(const JsonReader& reader) {
  std::vector<neat::SlotRef> slots;
  for (std::size_t i = 0; i < reader.array_size(); ++i) {
    const JsonReader entry = reader.element(i);
    slots.push_back({static_cast<std::size_t>(entry.field("generation").unsigned_integer(1u << 30)),
                     static_cast<std::size_t>(
                         entry.field("slot").unsigned_integer(neat::kPopulationSize - 1))});
  }
  return slots;
}

}  // namespace dancevo::formats
