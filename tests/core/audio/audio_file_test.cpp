#include "audio/audio_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "audio/onsets.hpp"
#include "audio/song_analysis.hpp"
#include "common/errors.hpp"

namespace dancevo::audio {
namespace {

const std::filesystem::path kCodec = std::filesystem::path(DANCEVO_TEST_DATA) / "codec";

std::vector<float> decode_all(const std::filesystem::path& path) {
  AudioFile file(path);
  std::vector<float> all, block(4096);
  while (const std::size_t got = file.read_mono(block))
    all.insert(all.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(got));
  return all;
}

// The reference signal of tests/data/codec/README.md, mixed to mono, quantised
// to 16 bits per channel as the WAV holds it.
std::vector<float> reference_mono(double rate) {
  const double pi = std::acos(-1.0);
  const auto frames = static_cast<std::size_t>(std::lround(1.5 * rate));
  auto click = [](double t, double c) { return t >= c ? 0.4 * std::exp(-(t - c) / 0.002) : 0.0; };
  std::vector<float> mono(frames);
  for (std::size_t n = 0; n < frames; ++n) {
    const double t = static_cast<double>(n) / rate;
    const double l = 0.30 * std::sin(2 * pi * 440 * t) + 0.20 * std::sin(2 * pi * 1000 * t) +
                     click(t, 0.25) + click(t, 0.75) + click(t, 1.25);
    const double r = 0.30 * std::sin(2 * pi * 660 * t) + 0.15 * std::sin(2 * pi * 220 * t) +
                     click(t, 0.50) + click(t, 1.00);
    const auto q = [](double x) { return static_cast<double>(std::lround(x * 32767)) / 32768.0; };
    mono[n] = static_cast<float>((q(l) + q(r)) / 2);
  }
  return mono;
}

double max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  return worst;
}

TEST(AudioFile, ReadsTheHeader) {
  AudioFile f(kCodec / "ref_44100_stereo.flac");
  EXPECT_EQ(f.info().sample_rate, 44100);
  EXPECT_EQ(f.info().channels, 2);
  EXPECT_EQ(f.info().frames, 66150);
  EXPECT_NE(f.info().format.find("FLAC"), std::string::npos);
}

TEST(AudioFile, StereoIsMixedToTheMeanOfItsChannels) {
  const auto mono = decode_all(kCodec / "ref_44100_stereo_s16.wav");
  const auto expected = reference_mono(44100);
  ASSERT_EQ(mono.size(), expected.size());
  // Two 16-bit quantisations apart at most (libm may round a half differently).
  EXPECT_LE(max_difference(mono, expected), 2.0 / 32768);
}

TEST(AudioFile, EveryFormatDecodesToTheSameSamples) {
  const auto reference = decode_all(kCodec / "ref_44100_stereo_s16.wav");
  struct Case {
    const char* file;
    double tolerance;
  };
  // Lossless formats exactly; Vorbis and 192 kbps MP3 within what their encoders
  // lose (measured 0.02 and 0.043 at worst, at the clicks). libsndfile removes
  // the MP3 encoder's delay and padding, so the lengths agree too.
  for (const Case c : {Case{"ref_44100_stereo_f32.wav", 0.0}, Case{"ref_44100_stereo.flac", 0.0},
                       Case{"ref_44100_stereo.ogg", 0.03}, Case{"ref_44100_stereo.mp3", 0.06}}) {
    const auto decoded = decode_all(kCodec / c.file);
    EXPECT_EQ(decoded.size(), reference.size()) << c.file;
    EXPECT_LE(max_difference(decoded, reference), c.tolerance) << c.file;
  }
}

TEST(AudioFile, OtherRatesGivePulsesAtTheSameTimes) {
  // The clicks of the reference (every 0.25 s from 0.25 to 1.25 s) at 22.05,
  // 44.1 and 48 kHz: resampled to 44.1 kHz, each is heard at the same step.
  const std::vector<double> clicks{0.25, 0.50, 0.75, 1.00, 1.25};
  for (const char* file :
       {"ref_44100_stereo_s16.wav", "ref_22050_stereo_s16.wav", "ref_48000_mono.flac"}) {
    const auto pulses = analyze_audio_file(kCodec / file, musical_preset()).pulses;
    const auto onsets = pick_onsets(pulses);
    ASSERT_EQ(onsets.size(), clicks.size()) << file;
    for (std::size_t i = 0; i < clicks.size(); ++i)
      // the step whose window holds the click, give or take one
      EXPECT_NEAR(onsets[i], clicks[i], 1.5 * kStepSeconds) << file << " click " << i;
  }
}

void expect_rejected(const std::filesystem::path& path, const std::string& problem) {
  try {
    analyze_audio_file(path, paper_preset());
    FAIL() << path << " was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    EXPECT_NE(error.problem().find(problem), std::string::npos) << error.what();
  }
}

TEST(AudioFile, BadFilesGetAClearErrorNamingTheFile) {
  expect_rejected(kCodec / "empty.mp3", "the file is empty");
  expect_rejected(kCodec / "random.mp3", "is not a WAV, FLAC, OGG/Vorbis or MP3 file");
  expect_rejected(kCodec / "truncated.mp3", "is not a WAV, FLAC, OGG/Vorbis or MP3 file");
  expect_rejected(kCodec / "truncated_half.mp3", "truncated");
  expect_rejected(kCodec / "truncated.flac", "decoding failed");
  expect_rejected(kCodec / "nosamples.wav", "holds no audio samples");
  expect_rejected(kCodec / "notaudio.ogg", "is not a WAV, FLAC, OGG/Vorbis or MP3 file");
  expect_rejected(kCodec / "no_such_song.wav", "no such file");
  expect_rejected(kCodec, "is a folder");
}

}  // namespace
}  // namespace dancevo::audio
