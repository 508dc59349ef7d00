#pragma once
// The bone maps compiled into the library (cpp/motion/bone_maps/*.json, copied
// in at build time like the channel map), so the add-on needs no file beside it.
#include <string_view>
#include <vector>

#include "motion/bone_map.hpp"

namespace dancevo::motion {

// "dancer", "rigify-metarig", "rigify", "mixamo", in that order.
std::vector<std::string_view> bone_map_preset_names();

// The exact JSON text of a preset; InputError("<built-in bone maps>", ...) for
// an unknown name.
std::string_view bone_map_preset_json(std::string_view name);

// The embedded texts (generated sources, one per file).
std::string_view bone_map_dancer_json() noexcept;
std::string_view bone_map_rigify_metarig_json() noexcept;
std::string_view bone_map_rigify_json() noexcept;
std::string_view bone_map_mixamo_json() noexcept;

}  // namespace dancevo::motion
