// The leg solve's flips bridged (LegPlanter::bridge_flips, GROUNDING.md
// "Flips bridged"), on a made-up planted dance beside its danced one: a
// correction that flips away for a few frames and comes back is eased across;
// one that stays away, or stays away too long, and the dance's own moves are
// left as they are.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grounding/grounder.hpp"
#include "grounding/planted_legs.hpp"
#include "grounding_rigs.hpp"

namespace dancevo::grounding {
namespace {

using namespace rigs;

constexpr double kFps = 30.0;  // flip_seconds 0.13: flips of up to 4 frames
constexpr std::size_t kFrames = 20;

struct Legs {
  Grounder grounder{body(), dancer_map(), dancer_skeleton(body()), {}, std::nullopt, "dancer"};
  LegPlanter planter{body(), grounder.body()};
};

std::size_t channel(const std::string& name) { return *body().channel_index(name); }

// A dance whose left thigh swings slowly (the danced one), and the same
// dance planted with the left leg's pitch corrected by `correction(f)`.
struct Dances {
  std::vector<double> danced, planted;
};
Dances with_correction(const std::function<double(std::size_t)>& correction) {
  Dances d;
  d.danced = dance(kFrames, [](std::size_t f, const SetChannel& set) {
    set("thigh.L.pitch", 10.0 + 0.5 * static_cast<double>(f));
    set("shin.L.pitch", 20.0);
  });
  d.planted = d.danced;
  for (std::size_t f = 0; f < kFrames; ++f)
    d.planted[f * motion::kChannelCount + channel("thigh.L.pitch")] += correction(f);
  return d;
}

double pitch(const std::vector<double>& degrees, std::size_t f) {
  return degrees[f * motion::kChannelCount + channel("thigh.L.pitch")];
}

TEST(BridgeFlips, AShortFlipOfTheCorrectionIsEasedAcross) {
  const Legs legs;
  // Corrected by 5 degrees, flipping to 65 for frames 8 to 10, back to 5.
  Dances d = with_correction([](std::size_t f) { return f >= 8 && f <= 10 ? 65.0 : 5.0; });
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, {}, planted), 3u);
  for (std::size_t f = 0; f < kFrames; ++f)
    EXPECT_NEAR(pitch(planted.degrees, f), pitch(d.danced, f) + 5.0, 1e-12) << "frame " << f;
  // Nothing else changed: the other channels, the right leg.
  for (std::size_t i = 0; i < planted.degrees.size(); ++i) {
    if (i % motion::kChannelCount != channel("thigh.L.pitch")) {
      EXPECT_EQ(planted.degrees[i], d.planted[i]);
    }
  }
}

TEST(BridgeFlips, TheCorrectionIsEasedBetweenTheFramesEitherSide) {
  const Legs legs;
  // From 0 before the flip to 8 after it (within flip_return_degrees).
  Dances d = with_correction([](std::size_t f) { return f < 8 ? 0.0 : f <= 9 ? -50.0 : 8.0; });
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, {}, planted), 2u);
  EXPECT_NEAR(pitch(planted.degrees, 8), pitch(d.danced, 8) + 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(pitch(planted.degrees, 9), pitch(d.danced, 9) + 16.0 / 3.0, 1e-12);
}

TEST(BridgeFlips, ACorrectionThatStaysAwayIsKept) {
  const Legs legs;
  // Too long a flip (6 frames, flip_seconds is 4), and one that never comes back.
  for (const auto& correction :
       {std::function<double(std::size_t)>(
            [](std::size_t f) { return f >= 6 && f <= 11 ? 60.0 : 0.0; }),
        std::function<double(std::size_t)>([](std::size_t f) { return f >= 8 ? 60.0 : 0.0; })}) {
    Dances d = with_correction(correction);
    LegPlanter::Planted planted;
    planted.degrees = d.planted;
    EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, {}, planted), 0u);
    EXPECT_EQ(planted.degrees, d.planted);
  }
}

TEST(BridgeFlips, TheDancesOwnKickIsItsOwn) {
  const Legs legs;
  // The danced thigh kicks up 60 degrees for two frames; the planting leaves it.
  Dances d = with_correction([](std::size_t) { return 0.0; });
  for (const std::size_t f : {9u, 10u}) {
    d.danced[f * motion::kChannelCount + channel("thigh.L.pitch")] += 60.0;
    d.planted[f * motion::kChannelCount + channel("thigh.L.pitch")] += 60.0;
  }
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, {}, planted), 0u);
  EXPECT_EQ(planted.degrees, d.planted);
}

TEST(BridgeFlips, TheEasedAnglesStayWithinTheirLimits) {
  const Legs legs;
  // The danced pitch 88 at frame 9 (the limit is 90): a correction eased to
  // 5 there would take it past.
  Dances d = with_correction([](std::size_t f) { return f == 9 ? -60.0 : 5.0; });
  d.danced[9 * motion::kChannelCount + channel("thigh.L.pitch")] = 88.0;
  d.planted[9 * motion::kChannelCount + channel("thigh.L.pitch")] = 28.0;
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, {}, planted), 1u);
  EXPECT_EQ(pitch(planted.degrees, 9), body().channels[channel("thigh.L.pitch")].max_degrees);
}

TEST(BridgeFlips, NoneAtZeroSecondsAndDancesOfOneLength) {
  const Legs legs;
  Dances d = with_correction([](std::size_t f) { return f == 9 ? 60.0 : 0.0; });
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  GroundingParameters none;
  none.flip_seconds = 0.0;
  EXPECT_EQ(legs.planter.bridge_flips(d.danced, kFps, none, planted), 0u);
  d.danced.resize(d.danced.size() - motion::kChannelCount);
  EXPECT_THROW(legs.planter.bridge_flips(d.danced, kFps, {}, planted), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::grounding
