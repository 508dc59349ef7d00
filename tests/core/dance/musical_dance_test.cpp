// Dancers of random populations on synthetic songs whose answers are known:
// the `musical` model stands still in silence, hits the clicks at any tempo and
// moves more when the song is louder; the `paper` model dances as it always did.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "../audio/signals.hpp"
#include "audio/song_analysis.hpp"
#include "dance/choreographer.hpp"
#include "measure/dance_figures.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "formats/dancer_file.hpp"
#include "formats/input_kinds.hpp"
#include "neat/population.hpp"
#include "song/song.hpp"

namespace dancevo::dance {
namespace {

constexpr double kFps = 30.0;
constexpr std::size_t kChannels = 34;
const std::filesystem::path kSamples =
    std::filesystem::path(DANCEVO_TEST_DATA) / ".." / ".." / "samples";

// Clicks over a soft pad (a 220 Hz tone at `pad` amplitude), so that the
// song is never silent between its beats.
std::vector<float> song_of_clicks(double bpm, double seconds, double gain = 1.0,
                                  double pad = 0.02) {
  std::vector<float> song = test::click_train(bpm, seconds);
  for (std::size_t n = 0; n < song.size(); ++n)
    song[n] = static_cast<float>(
        gain * (song[n] + pad * std::sin(2 * test::kPi * 220.0 * static_cast<double>(n) /
                                         kReferenceSampleRate)));
  return song;
}

struct Heard {
  InputMatrix inputs;
  Rhythm rhythm;
};

Heard hear(const std::vector<float>& samples) {
  auto analysis = audio::analyze_samples(samples, audio::musical_preset());
  return {std::move(analysis.pulses), std::move(analysis.rhythm)};
}

std::vector<neat::Genome> dancers(std::uint64_t seed) {
  const auto population = neat::Population::random(InputKind::audio, formats::dancer_shape(InputKind::audio), seed);
  std::vector<neat::Genome> genomes;
  for (const auto& dancer : population.current().dancers) genomes.push_back(dancer.genome);
  return genomes;
}

const motion::Motion kMusical{motion::MotionModel::musical, {}, false};

std::vector<motion::Performance> perform(const std::vector<neat::Genome>& genomes,
                                         const Heard& heard) {
  Choreographer choreographer(motion::humanoid_34());
  std::vector<motion::Performance> result;
  for (const auto& genome : genomes)
    result.push_back(choreographer.perform(genome, heard.inputs, heard.rhythm, kMusical, kFps));
  return result;
}

std::vector<double> grid(double first, double period, double until) {
  std::vector<double> times;
  for (double t = first; t < until; t += period) times.push_back(t);
  return times;
}

std::size_t peak_bin(const measure::BeatFold& fold) {
  return static_cast<std::size_t>(std::max_element(fold.profile.begin(), fold.profile.end()) -
                                  fold.profile.begin());
}

double mean_speed(const motion::Performance& p, double from, double to) {
  const auto speed = measure::joint_speed(p);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < speed.size(); ++f) {
    const double t = static_cast<double>(f) / kFps;
    if (t >= from && t < to) sum += speed[f], ++n;
  }
  return sum / static_cast<double>(n);
}

// 8 s of music, 6 s of digital silence, 8 s of music. In the silence, once the
// loudness window (half of 0.5 s) and the reach window (half of 2 s) have let
// go, not a single angle changes: stillness within 0 degrees from 1.3 s after
// the silence starts to 1.3 s before it ends, and at most 5% of the speed over
// all of it.
TEST(MusicalDance, StandsStillInDigitalSilence) {
  std::vector<float> song = song_of_clicks(124.0, 8.0);
  song.resize(song.size() + 6 * 44100, 0.0f);
  const auto after = song_of_clicks(124.0, 8.0);
  song.insert(song.end(), after.begin(), after.end());
  const Heard heard = hear(song);
  for (const auto& p : perform(dancers(11), heard)) {
    for (std::size_t f = 1; f < p.frames; ++f) {
      const double t = static_cast<double>(f) / kFps;
      if (t < 8.0 + 1.3 || t > 14.0 - 1.3) continue;
      for (std::size_t c = 0; c < kChannels; ++c)
        ASSERT_EQ(p.degrees[f * kChannels + c], p.degrees[(f - 1) * kChannels + c]) << t;
    }
    const auto figures = measure::dance_figures(p, heard.rhythm, heard.rhythm.beats);
    EXPECT_LE(figures.silence_ratio, 0.05);
  }
}

// At 120 bpm the speed, folded over the clicks, peaks in the first quarter of
// the beat (the move hits the click and settles), the fold varies by at least
// half its mean, and at least 5 times more than over a grid 13% too slow.
TEST(MusicalDance, HitsTheClicksOfA120BpmTrain) {
  const Heard heard = hear(song_of_clicks(120.0, 30.0));
  const auto clicks = grid(0.5, 0.5, 30.0);
  for (const auto& p : perform(dancers(5), heard)) {
    const auto figures = measure::dance_figures(p, heard.rhythm, clicks);
    EXPECT_LE(peak_bin(figures.beat), 1u);
    EXPECT_GE(figures.beat.modulation, 0.5);
    EXPECT_GE(figures.beat.modulation, 5.0 * figures.beat_control);
  }
}

// The same dancer follows the train at 90 and at 150 bpm. At 90 bpm a beat
// (0.67 s) is longer than accent_longest, so it is accented on its halves:
// folded over the half-beat grid the speed peaks in its first quarter.
TEST(MusicalDance, FollowsTheTrainAt90And150Bpm) {
  const auto genomes = dancers(23);
  for (const double bpm : {90.0, 150.0}) {
    const Heard heard = hear(song_of_clicks(bpm, 30.0));
    const double beat = 60.0 / bpm;
    const double accent = beat > motion::MusicalParameters{}.accent_longest ? beat / 2 : beat;
    for (const auto& p : perform(genomes, heard)) {
      const auto speed = measure::joint_speed(p);
      const auto fold = measure::fold_over_beats(speed, kFps, grid(0.5, accent, 30.0), {});
      EXPECT_LE(peak_bin(fold), 1u) << bpm;
      const auto figures = measure::dance_figures(p, heard.rhythm, grid(0.5, beat, 30.0));
      EXPECT_GE(figures.beat.modulation, 5.0 * figures.beat_control) << bpm;
    }
  }
}

// 15 s, then the same 15 s 20 dB louder: the dancers move at least twice as
// fast, and further from their rest pose, in the louder half.
TEST(MusicalDance, MovesMoreWhenTheSongIs20DbLouder) {
  std::vector<float> song = song_of_clicks(128.0, 15.0, 0.1);
  const auto louder = song_of_clicks(128.0, 15.0, 1.0);
  song.insert(song.end(), louder.begin(), louder.end());
  const Heard heard = hear(song);
  for (const auto& p : perform(dancers(3), heard)) {
    EXPECT_GE(mean_speed(p, 17.0, 30.0), 2.0 * mean_speed(p, 1.0, 13.0));
    double near = 0.0, far = 0.0;
    for (std::size_t f = 0; f < p.frames; ++f) {
      const double t = static_cast<double>(f) / kFps;
      for (std::size_t c = 0; c < kChannels; ++c) {
        const double a = std::abs(p.degrees[f * kChannels + c]);
        if (t >= 3.0 && t < 13.0) near += a;
        if (t >= 18.0 && t < 28.0) far += a;
      }
    }
    EXPECT_GT(far, near);
  }
}

// A dancer file (which dances `paper`, as every file made before the musical
// model) dances the frames recorded before the model existed, to the printed digits.
void expect_golden(const std::filesystem::path& dancer_file, const std::filesystem::path& song,
                   double fps, const std::filesystem::path& golden) {
  const auto dancer = formats::read_dancer_file(dancer_file);
  const auto heard = song::listen(song);
  Choreographer choreographer(motion::humanoid_34());
  const auto performance = choreographer.perform(dancer.genome, heard.inputs, fps);
  std::ifstream in(golden);
  std::string line;
  std::getline(in, line);  // header
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string cell;
    std::getline(fields, cell, ',');
    const auto frame = static_cast<std::size_t>(std::lround(std::stod(cell) * fps));
    ASSERT_LT(frame, performance.frames);
    for (std::size_t c = 0; c < kChannels; ++c) {
      ASSERT_TRUE(std::getline(fields, cell, ','));
      const double expected = std::stod(cell);
      ASSERT_NEAR(performance.degrees[frame * kChannels + c], expected,
                  1e-6 * std::max(1.0, std::abs(expected)))
          << golden.filename() << " frame " << frame << " channel " << c;
    }
    ++rows;
  }
  EXPECT_GT(rows, 60u);
}

TEST(PaperDance, DancesExactlyAsBefore) {
  const std::filesystem::path data(DANCEVO_TEST_DATA);
  expect_golden(data / "neat" / "audio_dancer.json", kSamples / "demo_dnb.wav", 30.0,
                data / "motion" / "paper_audio_dancer_demo_30fps.csv");
  expect_golden(data / "neat" / "midi_dancer.json", kSamples / "demo_dnb.mid", 24.0,
                data / "motion" / "paper_midi_dancer_demo_24fps.csv");
}

}  // namespace
}  // namespace dancevo::dance
