// Turning again only some of the dancer's bones (Retargeter::world_turns_from,
// what the grounding's planted feet pose the legs with): the same turns, to the
// bit, as turning the whole frame; which retargeters may share the dancer's
// turns (turns_dancer_like); wrong sizes refused.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "motion/retarget.hpp"
#include "retarget_rigs.hpp"

namespace dancevo::motion {
namespace {

using namespace retarget_rigs;

// A rig whose every bone is rolled differently, so that the target rests and
// the alignments are no identities.
Rig rolled_rig() {
  return turned_rig([](std::size_t k) {
    const double half = 0.21 * static_cast<double>(k + 1);
    return Quaternion{std::cos(half), 0.0, std::sin(half), 0.0};
  });
}

TEST(RetargetTurnsFrom, TurnsAsTheWholeFrameWhenOnlyTheLaterBonesDiffer) {
  std::mt19937 random(7);
  const Rig rig = rolled_rig();
  const std::size_t thigh = *body().bone_index("thigh.L");
  for (const auto rest : {RestAlignment::dancer, RestAlignment::target}) {
    const Retargeter retargeter(body(), dancer_map(rest), rig.given, "test");
    const auto danced = random_dance(10, random, 1.2);
    const auto other = random_dance(10, random, 1.2);
    for (std::size_t f = 0; f < 10; ++f) {
      // `changed`: the danced frame with the channels of the bones from
      // `from` on taken from another frame.
      for (const std::size_t from : {std::size_t{0}, thigh, body().bones.size()}) {
        std::vector<double> changed(danced.begin() + f * kChannelCount,
                                    danced.begin() + (f + 1) * kChannelCount);
        for (std::size_t c = 0; c < kChannelCount; ++c)
          if (*body().bone_index(body().channels[c].bone) >= from)
            changed[c] = other[f * kChannelCount + c];
        Retargeter::Scratch scratch;
        std::vector<Quaternion> whole(retargeter.bone_count()), again(retargeter.bone_count());
        retargeter.world_turns(std::span(danced).subspan(f * kChannelCount, kChannelCount), whole,
                               scratch);
        const std::vector<Quaternion> dancer = scratch.dancer_world;
        ASSERT_EQ(dancer.size(), retargeter.dancer_bone_count());
        retargeter.world_turns(changed, whole, scratch);
        Retargeter::Scratch fresh;
        const auto before = std::span(dancer).first(from);
        retargeter.world_turns_from(changed, from, before, again, fresh);
        for (std::size_t t = 0; t < whole.size(); ++t)
          for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(again[t][i], whole[t][i]) << t;
        // The handed-in turns are used for the bones before `from`: wrong ones show.
        if (from > 0) {
          std::vector<Quaternion> wrong(before.begin(), before.end());
          wrong[0] = {0.0, 1.0, 0.0, 0.0};
          retargeter.world_turns_from(changed, from, wrong, again, fresh);
          EXPECT_NE(again[0], whole[0]);
        }
      }
    }
  }
}

TEST(RetargetTurnsFrom, SharesTheDancersTurnsOnlyWhenTheyAreTurnedAlike) {
  const Rig own = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  const Retargeter dancer(body(), dancer_map(), own.given, "test");
  // Other rests and another facing: the dancer's bones still turn alike.
  EXPECT_TRUE(
      dancer.turns_dancer_like(Retargeter(body(), dancer_map(), rolled_rig().given, "test", 30.0)));
  BoneMap signed_map = dancer_map();
  signed_map.channels[*body().channel_index("spine.pitch")].sign = -1;
  EXPECT_FALSE(dancer.turns_dancer_like(Retargeter(body(), signed_map, own.given, "test")));
  BoneMap limited = dancer_map();
  limited.channels[*body().channel_index("thigh.R.roll")].max_degrees -= 1.0;
  EXPECT_FALSE(dancer.turns_dancer_like(Retargeter(body(), limited, own.given, "test")));
}

TEST(RetargetTurnsFrom, WrongSizesAreRefused) {
  const Rig own = turned_rig([](std::size_t) { return Quaternion{1, 0, 0, 0}; });
  const Retargeter retargeter(body(), dancer_map(), own.given, "test");
  const std::vector<double> frame(kChannelCount, 0.0);
  const std::vector<Quaternion> dancer(retargeter.dancer_bone_count(), {1, 0, 0, 0});
  const auto none = std::span(dancer).first(0);
  std::vector<Quaternion> out(retargeter.bone_count());
  Retargeter::Scratch scratch;
  const std::vector<double> short_frame(kChannelCount - 1, 0.0);
  EXPECT_THROW(retargeter.world_turns_from(short_frame, 0, none, out, scratch),
               std::invalid_argument);
  // The turns handed in are those of the bones before from_bone, no more, no fewer.
  EXPECT_THROW(retargeter.world_turns_from(frame, 2, std::span(dancer).first(3), out, scratch),
               std::invalid_argument);
  EXPECT_THROW(retargeter.world_turns_from(frame, 0, dancer, out, scratch), std::invalid_argument);
  EXPECT_THROW(retargeter.world_turns_from(frame, dancer.size() + 1, dancer, out, scratch),
               std::invalid_argument);
  std::vector<Quaternion> short_out(retargeter.bone_count() - 1);
  EXPECT_THROW(retargeter.world_turns_from(frame, 0, none, short_out, scratch),
               std::invalid_argument);
  EXPECT_NO_THROW(retargeter.world_turns_from(frame, 0, none, out, scratch));
  EXPECT_NO_THROW(retargeter.world_turns_from(frame, dancer.size(), dancer, out, scratch));
}

}  // namespace
}  // namespace dancevo::motion
