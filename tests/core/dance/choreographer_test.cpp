#include "dance/choreographer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "neat/mutation.hpp"
#include "neat/network.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace dancevo::dance {
namespace {

const std::filesystem::path kSamples =
    std::filesystem::path(DANCEVO_TEST_DATA) / ".." / ".." / "samples";

const InputMatrix& demo_song() {
  static const InputMatrix song = song::listen(kSamples / "demo_dnb.wav").inputs;
  return song;
}

neat::Population grown_population() {
  auto population = neat::Population::random(InputKind::audio, {16, motion::kChannelCount}, 2010);
  for (std::size_t pick : {0u, 3u, 1u, 4u, 2u, 2u}) population.mutate(pick, 0.8);
  return population;
}

TEST(Choreographer, IsTheNetworkFollowedByTheMotorModel) {
  const auto population = grown_population();
  const neat::Genome& genome = population.dancer(1).genome;
  Choreographer choreographer(motion::humanoid_34());
  const auto performance = choreographer.perform(genome, demo_song(), 30);
  const auto outputs = neat::evaluate(neat::Network(genome), demo_song());
  const auto expected = motion::perform(outputs, demo_song().steps(), demo_song().step_seconds, 30,
                                        motion::humanoid_34());
  ASSERT_EQ(performance.degrees.size(), expected.degrees.size());
  EXPECT_EQ(performance.degrees, expected.degrees);
}

TEST(Choreographer, FiveDancersInOneCallMatchOneByOne) {
  const auto population = grown_population();
  std::vector<neat::Genome> five;
  for (const auto& dancer : population.current().dancers) five.push_back(dancer.genome);
  Choreographer choreographer(motion::humanoid_34());
  const std::size_t frames = choreographer.frames(demo_song(), 24);
  std::vector<double> all(5 * frames * 34);
  choreographer.perform_into(five, demo_song(), 24, all);
  for (std::size_t d = 0; d < 5; ++d) {
    const auto one = choreographer.perform(five[d], demo_song(), 24);
    for (std::size_t i = 0; i < one.degrees.size(); i += 97)
      ASSERT_EQ(all[d * frames * 34 + i], one.degrees[i]) << "dancer " << d << " value " << i;
  }
  // Different dancers dance differently.
  EXPECT_NE(std::vector<double>(all.begin(), all.begin() + 34 * 100),
            std::vector<double>(all.begin() + frames * 34, all.begin() + frames * 34 + 34 * 100));
}

TEST(Choreographer, TheSameDanceAtAnyFrameRate) {
  // 24, 30 and 60 fps share every 1/6 s: frame 4k at 24 fps, 5k at 30, 10k at 60.
  const auto population = grown_population();
  Choreographer choreographer(motion::humanoid_34());
  const auto at24 = choreographer.perform(population.dancer(2).genome, demo_song(), 24);
  const auto at30 = choreographer.perform(population.dancer(2).genome, demo_song(), 30);
  const auto at60 = choreographer.perform(population.dancer(2).genome, demo_song(), 60);
  std::size_t shared = 0;
  for (std::size_t k = 0; 10 * k < at60.frames && 4 * k < at24.frames && 5 * k < at30.frames;
       ++k, ++shared)
    for (std::size_t c = 0; c < 34; ++c) {
      // Stated tolerance: 1e-9 degrees (the phase is integrated on the song's grid).
      ASSERT_NEAR(at24.frame(4 * k)[c], at60.frame(10 * k)[c], 1e-9);
      ASSERT_NEAR(at30.frame(5 * k)[c], at60.frame(10 * k)[c], 1e-9);
    }
  EXPECT_GT(shared, 60u);
}

TEST(Choreographer, RefusesADancerThatHearsAnotherKindOfSong) {
  const auto midi_population = neat::Population::random(InputKind::midi, {4, 34}, 1);
  Choreographer choreographer(motion::humanoid_34());
  EXPECT_THROW(choreographer.perform(midi_population.dancer(0).genome, demo_song(), 30),
               std::invalid_argument);
  std::vector<double> too_small(10);
  const auto audio = neat::Population::random(InputKind::audio, {16, motion::kChannelCount}, 1);
  EXPECT_THROW(
      choreographer.perform_into(std::span(&audio.dancer(0).genome, 1), demo_song(), 30, too_small),
      std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::dance
