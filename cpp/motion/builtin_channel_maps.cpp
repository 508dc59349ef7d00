#include "motion/builtin_channel_maps.hpp"

namespace dancevo::motion {

const ChannelMap& humanoid_34() {
  // A constant built on first use (thread-safe since C++11): no mutable global.
  static const ChannelMap map = parse_channel_map(humanoid_34_json(), "<built-in humanoid-34>");
  return map;
}

}  // namespace dancevo::motion
