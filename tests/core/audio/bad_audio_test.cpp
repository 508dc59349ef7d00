// Songs that are broken in the ways tests/BAD_INPUTS.md lists, made here as
// WAV bytes so that each one is exactly the fault it names: every one gives an
// InputError naming the file and the problem, or is heard for what it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "audio/song_analysis.hpp"
#include "common/errors.hpp"

namespace dancevo::audio {
namespace {

namespace fs = std::filesystem;

void put16(std::string& out, std::uint16_t v) {
  out += static_cast<char>(v & 0xFF);
  out += static_cast<char>(v >> 8);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, static_cast<std::uint16_t>(v & 0xFFFF));
  put16(out, static_cast<std::uint16_t>(v >> 16));
}

// A canonical WAV header; `data_bytes` is what the header declares.
std::string wav_header(std::uint32_t rate, std::uint16_t channels, std::uint16_t bits,
                       bool is_float, std::uint32_t data_bytes) {
  std::string out = "RIFF";
  put32(out, 36 + data_bytes);
  out += "WAVEfmt ";
  put32(out, 16);
  put16(out, is_float ? 3 : 1);
  put16(out, channels);
  put32(out, rate);
  put32(out, rate * channels * bits / 8);
  put16(out, static_cast<std::uint16_t>(channels * bits / 8));
  put16(out, bits);
  out += "data";
  put32(out, data_bytes);
  return out;
}

std::string float_wav(std::uint32_t rate, const std::vector<float>& samples) {
  std::string out = wav_header(rate, 1, 32, true, static_cast<std::uint32_t>(samples.size() * 4));
  for (const float s : samples) {
    std::uint32_t bits = 0;
    static_assert(sizeof bits == sizeof s);
    std::memcpy(&bits, &s, sizeof s);
    put32(out, bits);
  }
  return out;
}

std::vector<float> tone(std::size_t frames) {
  std::vector<float> samples(frames);
  for (std::size_t n = 0; n < frames; ++n)
    samples[n] = static_cast<float>(0.5 * std::sin(static_cast<double>(n) * 0.05));
  return samples;
}

class BadAudio : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("dancevo-bad-audio-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<long>(bytes.size()));
    return path;
  }

  // The whole message, "path: problem", as the user sees it.
  static std::string error_of(const fs::path& path) {
    try {
      analyze_audio_file(path, musical_preset());
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), path);
      return error.what();
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
  }

  fs::path dir_;
};

TEST_F(BadAudio, ZeroHertzSampleRate) {
  const fs::path song = write("zero_rate.wav", float_wav(0, tone(8000)));
  const std::string message = error_of(song);
  // libsndfile itself refuses a 0 Hz header before we see it.
  EXPECT_EQ(message, song.string() +
                         ": is not a WAV, FLAC, OGG/Vorbis or MP3 file that can be read, or it is "
                         "damaged (its header declares a sample rate of 0 Hz or is incomplete)");
}

TEST_F(BadAudio, ZeroChannels) {
  std::string bytes = wav_header(8000, 0, 16, false, 1000);
  bytes.resize(bytes.size() + 1000);
  EXPECT_EQ(error_of(write("no_channels.wav", bytes)),
            (dir_ / "no_channels.wav").string() +
                ": is not a WAV, FLAC, OGG/Vorbis or MP3 file that can be read, or it is damaged "
                "(Channel count is zero.)");
}

TEST_F(BadAudio, AbsurdSampleRatesAreNamed) {
  EXPECT_EQ(
      error_of(write("one_hertz.wav", float_wav(1, tone(100)))),
      (dir_ / "one_hertz.wav").string() + ": sample rate 1 Hz is not supported (8 to 192 kHz)");
  EXPECT_EQ(error_of(write("huge_rate.wav", float_wav(2000000000, tone(8000)))),
            (dir_ / "huge_rate.wav").string() +
                ": sample rate 2000000000 Hz is not supported (8 to 192 kHz)");
}

TEST_F(BadAudio, NaNAndInfiniteSamplesNameTheirPlace) {
  auto samples = tone(16000);
  samples[12000] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(error_of(write("nan.wav", float_wav(8000, samples))),
            (dir_ / "nan.wav").string() +
                ": sample 12000 (at 1.500000 s) is not a finite number: the file is corrupt");
  samples[12000] = 0;
  samples[4000] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(error_of(write("inf.wav", float_wav(8000, samples))),
            (dir_ / "inf.wav").string() +
                ": sample 4000 (at 0.500000 s) is not a finite number: the file is corrupt");
}

// An uncompressed file cut short (a WAV whose data chunk declares 2 s but
// holds 0.5 s) is heard up to where it ends: libsndfile trims the declared
// length to the bytes there, so the core cannot tell it from a short song.
// Compressed files cut short are refused (AudioFile.BadFilesGetAClearError...).
TEST_F(BadAudio, AWavCutShortIsHeardUpToWhereItEnds) {
  std::string bytes = float_wav(8000, tone(16000));
  bytes.resize(bytes.size() / 4);  // the header still declares 16000 frames (2 s)
  const auto heard = analyze_audio_file(write("cut.wav", bytes), musical_preset());
  EXPECT_NEAR(heard.pulses.seconds(), 0.5, 0.05);
}

TEST_F(BadAudio, AHeaderAloneHoldsNoSamples) {
  EXPECT_EQ(error_of(write("header_only.wav", wav_header(8000, 1, 16, false, 0))),
            (dir_ / "header_only.wav").string() + ": the file holds no audio samples");
}

// libsndfile knows a file by its bytes, not its name: a WAV named .mp3 is
// heard as the WAV it is, giving the same pulses.
TEST_F(BadAudio, TheWrongExtensionIsHeardForWhatTheFileIs) {
  const std::string bytes = float_wav(22050, tone(44100));
  const auto as_wav = analyze_audio_file(write("song.wav", bytes), musical_preset());
  const auto as_mp3 = analyze_audio_file(write("song.mp3", bytes), musical_preset());
  EXPECT_EQ(as_mp3.source_format, as_wav.source_format);
  EXPECT_EQ(as_mp3.pulses.values, as_wav.pulses.values);
  EXPECT_GT(as_mp3.pulses.steps(), 80u);
}

// An hour of 8 kHz 8-bit mono (29 MB, made here): read block by block into
// 155,000 rows of 16 pulses, every one in [0, 1].
TEST_F(BadAudio, AnHourLongSongIsHeardWhole) {
  constexpr std::uint32_t kRate = 8000;
  constexpr std::uint32_t kFrames = 3600 * kRate;
  const fs::path song = dir_ / "hour.wav";
  {
    std::ofstream out(song, std::ios::binary);
    const std::string header = wav_header(kRate, 1, 8, false, kFrames);
    out.write(header.data(), static_cast<long>(header.size()));
    std::string second(kRate, '\x80');
    for (std::uint32_t n = 0; n < kRate; n += 2000) second[n] = '\xF0';  // a click every 1/4 s
    for (int s = 0; s < 3600; ++s) out.write(second.data(), static_cast<long>(second.size()));
  }
  const auto heard = analyze_audio_file(song, musical_preset());
  EXPECT_NEAR(heard.pulses.seconds(), 3600.0, 0.1);
  for (const float value : heard.pulses.values) {
    ASSERT_TRUE(value >= 0.0f && value <= 1.0f) << value;
  }
}

}  // namespace
}  // namespace dancevo::audio
