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

// bridge_flips on d.planted: how many leg frames it bridged, and the dance it left.
struct Bridged {
  std::size_t frames = 0;
  std::vector<double> degrees;
};
Bridged bridged(const Dances& d, const GroundingParameters& parameters = {}) {
  const Legs legs;
  LegPlanter::Planted planted;
  planted.degrees = d.planted;
  const std::size_t frames = legs.planter.bridge_flips(d.danced, kFps, parameters, planted);
  return {frames, planted.degrees};
}

TEST(BridgeFlips, AShortFlipOfTheCorrectionIsEasedAcross) {
  // Corrected by 5 degrees, flipping to 65 for frames 8 to 10, back to 5.
  Dances d = with_correction([](std::size_t f) { return f >= 8 && f <= 10 ? 65.0 : 5.0; });
  const Bridged b = bridged(d);
  EXPECT_EQ(b.frames, 3u);
  for (std::size_t f = 0; f < kFrames; ++f)
    EXPECT_NEAR(pitch(b.degrees, f), pitch(d.danced, f) + 5.0, 1e-12) << "frame " << f;
  // Nothing else changed: the other channels, the right leg.
  for (std::size_t i = 0; i < b.degrees.size(); ++i) {
    if (i % motion::kChannelCount != channel("thigh.L.pitch")) {
      EXPECT_EQ(b.degrees[i], d.planted[i]);
    }
  }
}

TEST(BridgeFlips, TheCorrectionIsEasedBetweenTheFramesEitherSide) {
  // From 0 before the flip to 8 after it (within flip_return_degrees).
  Dances d = with_correction([](std::size_t f) { return f < 8 ? 0.0 : f <= 9 ? -50.0 : 8.0; });
  const Bridged b = bridged(d);
  EXPECT_EQ(b.frames, 2u);
  EXPECT_NEAR(pitch(b.degrees, 8), pitch(d.danced, 8) + 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(pitch(b.degrees, 9), pitch(d.danced, 9) + 16.0 / 3.0, 1e-12);
}

TEST(BridgeFlips, ACorrectionThatStaysAwayIsKept) {
  // Too long a flip (6 frames, flip_seconds is 4), and one that never comes back.
  for (const auto& correction :
       {std::function<double(std::size_t)>(
            [](std::size_t f) { return f >= 6 && f <= 11 ? 60.0 : 0.0; }),
        std::function<double(std::size_t)>([](std::size_t f) { return f >= 8 ? 60.0 : 0.0; })}) {
    Dances d = with_correction(correction);
    const Bridged b = bridged(d);
    EXPECT_EQ(b.frames, 0u);
    EXPECT_EQ(b.degrees, d.planted);
  }
}

TEST(BridgeFlips, TheDancesOwnKickIsItsOwn) {
  // The danced thigh kicks up 60 degrees for two frames; the planting leaves it.
  Dances d = with_correction([](std::size_t) { return 0.0; });
  for (const std::size_t f : {9u, 10u}) {
    d.danced[f * motion::kChannelCount + channel("thigh.L.pitch")] += 60.0;
    d.planted[f * motion::kChannelCount + channel("thigh.L.pitch")] += 60.0;
  }
  const Bridged b = bridged(d);
  EXPECT_EQ(b.frames, 0u);
  EXPECT_EQ(b.degrees, d.planted);
}

TEST(BridgeFlips, TheEasedAnglesStayWithinTheirLimits) {
  // The danced pitch 88 at frame 9 (the limit is 90): a correction eased to
  // 5 there would take it past.
  Dances d = with_correction([](std::size_t f) { return f == 9 ? -60.0 : 5.0; });
  d.danced[9 * motion::kChannelCount + channel("thigh.L.pitch")] = 88.0;
  d.planted[9 * motion::kChannelCount + channel("thigh.L.pitch")] = 28.0;
  const Bridged b = bridged(d);
  EXPECT_EQ(b.frames, 1u);
  EXPECT_EQ(pitch(b.degrees, 9), body().channels[channel("thigh.L.pitch")].max_degrees);
}

TEST(BridgeFlips, NoneAtZeroSecondsAndDancesOfOneLength) {
  Dances d = with_correction([](std::size_t f) { return f == 9 ? 60.0 : 0.0; });
  GroundingParameters none;
  none.flip_seconds = 0.0;
  EXPECT_EQ(bridged(d, none).frames, 0u);
  EXPECT_EQ(bridged(d).frames, 1u);
  d.danced.resize(d.danced.size() - motion::kChannelCount);
  EXPECT_THROW(bridged(d), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::grounding
