#include "motion/bone_map_presets.hpp"

#include <array>
#include <string>
#include <utility>

#include "common/errors.hpp"

namespace dancevo::motion {

namespace {

using Text = std::string_view (*)() noexcept;
constexpr std::array<std::pair<std::string_view, Text>, 4> kPresets{{
    {"dancer", bone_map_dancer_json},
    {"rigify-metarig", bone_map_rigify_metarig_json},
    {"rigify", bone_map_rigify_json},
    {"mixamo", bone_map_mixamo_json},
}};

}  // namespace

std::vector<std::string_view> bone_map_preset_names() {
  std::vector<std::string_view> names;
  for (const auto& [name, text] : kPresets) names.push_back(name);
  return names;
}

std::string_view bone_map_preset_json(std::string_view name) {
  for (const auto& [preset, text] : kPresets)
    if (preset == name) return text();
  std::string known;
  for (const auto& [preset, text] : kPresets)
    known += (known.empty() ? "" : ", ") + std::string(preset);
  throw InputError("<built-in bone maps>",
                   "no bone map preset \"" + std::string(name) + "\" (there are: " + known + ")");
}

}  // namespace dancevo::motion
