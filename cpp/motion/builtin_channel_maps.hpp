#pragma once
// The channel maps compiled into the library, so that a dancer can move without
// any file beside the binary. The text is cpp/motion/channel_maps/*.json, copied
// in at build time.
#include <string_view>

#include "motion/channel_map.hpp"

namespace dancevo::motion {

// The name of the map every dancer uses unless its file names another.
inline constexpr std::string_view kDefaultChannelMapName = "humanoid-34";

// The exact text of channel_maps/humanoid-34.json (for the add-on's rig builder).
std::string_view humanoid_34_json() noexcept;

// humanoid-34.json parsed; parsed once, on first use, and never changed after.
const ChannelMap& humanoid_34();

}  // namespace dancevo::motion
