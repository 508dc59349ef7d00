// The body in parts (motion/body_parts.hpp).
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::motion {
namespace {

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> r;
  for (std::size_t c = from; c <= to; ++c) r.push_back(c);
  return r;
}

TEST(MotionBodyParts, EachChannelBelongsToExactlyOnePart) {
  const auto& map = humanoid_34();
  std::vector<int> owners(map.channels.size(), 0);
  for (const auto& part : body_parts())
    for (const std::size_t c : part_channels(map, part.name)) ++owners[c];
  for (std::size_t c = 0; c < owners.size(); ++c) EXPECT_EQ(owners[c], 1) << map.channels[c].name;
  EXPECT_EQ(part_channels(map, "all"), range(0, 33));
}

TEST(MotionBodyParts, PartsHoldTheChannelsTheHeaderSays) {
  const auto& map = humanoid_34();
  EXPECT_EQ(part_channels(map, "torso"), range(0, 7));
  EXPECT_EQ(part_channels(map, "head"), range(8, 11));
  EXPECT_EQ(part_channels(map, "arm.L"), range(12, 17));
  EXPECT_EQ(part_channels(map, "arm.R"), range(18, 23));
  EXPECT_EQ(part_channels(map, "arms"), range(12, 23));
  EXPECT_EQ(part_channels(map, "leg.L"), range(24, 28));
  EXPECT_EQ(part_channels(map, "legs"), range(24, 33));
  EXPECT_EQ(part_channels(map, " legs , arm.R,legs"), range(18, 33));  // each channel once
}

TEST(MotionBodyParts, UnknownOrEmptyNamesAreRefused) {
  const auto& map = humanoid_34();
  try {
    part_channels(map, "arms,tail");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("unknown body part 'tail' (choose head, torso"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(part_channels(map, ""), std::invalid_argument);
  EXPECT_THROW(part_channels(map, "arms,"), std::invalid_argument);
  EXPECT_THROW(part_channels(map, "Arms"), std::invalid_argument);
  ChannelMap odd = map;
  odd.channels[0].bone = "tail";
  EXPECT_THROW(part_channels(odd, "arms"), std::invalid_argument);
}

TEST(MotionBodyParts, PartNamesReadBackWhatPartChannelsGave) {
  const auto& map = humanoid_34();
  for (const char* parts :
       {"arms", "legs", "head", "torso,arm.L", "head,legs", "arm.R,leg.L", "all"})
    EXPECT_EQ(part_names(map, part_channels(map, parts)), parts);
  EXPECT_EQ(part_names(map, part_channels(map, "arm.L,arm.R")), "arms");
  EXPECT_EQ(part_names(map, part_channels(map, "head,torso,arms,legs")), "all");
  EXPECT_EQ(part_names(map, {}), "");
  // A part not held whole is not named.
  auto arms = part_channels(map, "arms");
  arms.pop_back();
  EXPECT_EQ(part_names(map, arms), "arm.L");
}

}  // namespace
}  // namespace dancevo::motion
