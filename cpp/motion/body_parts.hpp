#pragma once
// The body in parts, as animators think of it ("keep these legs, find better
// arms"): each channel of the humanoid-34 map belongs to exactly one part, by
// its bone. Breeding by parts (neat/part_scope.hpp, neat/graft.hpp) changes
// only the chosen parts' channels. CHANNELS.md lists which channels each part holds.
//
//   head   neck, head                             (channels 8-11)
//   torso  hips, spine, chest                     (0-7)
//   arm.L  upper_arm.L, forearm.L, hand.L         (12-17)
//   arm.R  upper_arm.R, forearm.R, hand.R         (18-23)
//   leg.L  thigh.L, shin.L, foot.L                (24-28)
//   leg.R  thigh.R, shin.R, foot.R                (29-33)
//
// A list of parts may also name the groups "arms" (arm.L, arm.R), "legs"
// (leg.L, leg.R) and "all".
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "motion/channel_map.hpp"

namespace dancevo::motion {

struct BodyPart {
  std::string_view name;
  std::span<const std::string_view> bones;
};

// The six parts, in the order above.
std::span<const BodyPart> body_parts() noexcept;

// The names a list of parts may use: the six parts, then "arms", "legs", "all".
std::vector<std::string_view> body_part_names();

// The channels (network outputs) of the named parts, ascending, each once.
// `parts` is a comma-separated list such as "arms,legs" (spaces around names
// are ignored; case matters). Throws std::invalid_argument naming an unknown
// part and the known ones, for an empty list, or when the map has a channel on
// a bone of no part.
std::vector<std::size_t> part_channels(const ChannelMap& map, std::string_view parts);

// The inverse, for showing what a generation changed: the parts whose channels
// `channels` holds, as part_channels reads them ("arms,leg.L"; a pair of arms
// or legs as its group, every part as "all"), in the order of body_parts(). A
// part only some of whose channels are held is not named; "" when none is
// whole. Channels outside the map are ignored.
std::string part_names(const ChannelMap& map, std::span<const std::size_t> channels);

}  // namespace dancevo::motion
