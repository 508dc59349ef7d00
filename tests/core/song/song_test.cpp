#include "song/song.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/errors.hpp"

namespace dancevo::song {
namespace {

const std::filesystem::path kSamples =
    std::filesystem::path(DANCEVO_TEST_DATA) / ".." / ".." / "samples";

TEST(Listen, AudioGivesSixteenPulsesAndMidiFourInputsOnTheSameStep) {
  const Heard audio = listen(kSamples / "demo_dnb.wav");
  const Heard midi = listen(kSamples / "demo_dnb.mid");
  EXPECT_EQ(audio.inputs.kind, InputKind::audio);
  EXPECT_EQ(audio.inputs.channels(), 16u);
  EXPECT_EQ(midi.inputs.kind, InputKind::midi);
  EXPECT_EQ(midi.inputs.channels(), 4u);
  EXPECT_DOUBLE_EQ(audio.inputs.step_seconds, midi.inputs.step_seconds);
  // The same 11 s song, as audio and as MIDI, lasts the same number of steps
  // (give or take the audio's dropped partial window).
  EXPECT_NEAR(static_cast<double>(audio.inputs.steps()), static_cast<double>(midi.inputs.steps()),
              1.0);
  EXPECT_NE(audio.description.find("44100 Hz"), std::string::npos) << audio.description;
}

TEST(Listen, AMidiFileIsKnownByItsBytesNotItsName) {
  const auto misnamed = std::filesystem::temp_directory_path() / "dancevo_midi_named.wav";
  std::filesystem::copy_file(kSamples / "demo_dnb.mid", misnamed,
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_TRUE(is_midi_file(misnamed));
  EXPECT_EQ(listen(misnamed).inputs.kind, InputKind::midi);
  std::filesystem::remove(misnamed);
}

TEST(Listen, ABrokenMidiFileNamesItselfAndItsProblem) {
  const auto broken = std::filesystem::temp_directory_path() / "dancevo_broken.mid";
  {
    std::ifstream in(kSamples / "demo_dnb.mid", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(broken, std::ios::binary) << bytes.substr(0, 40);  // cut inside the first track
  }
  try {
    listen(broken);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), broken);
    EXPECT_FALSE(error.problem().empty());
  }
  std::filesystem::remove(broken);
}

TEST(Listen, TracesOnlyWhenAskedFor) {
  ListenOptions options;
  EXPECT_TRUE(listen(kSamples / "demo_dnb.wav", options).traces.energy.empty());
  options.keep_traces = true;
  const Heard heard = listen(kSamples / "demo_dnb.wav", options);
  EXPECT_EQ(heard.traces.energy.size(), heard.inputs.values.size());
}

TEST(Listen, ProgressRunsToTheEndAndCanCancel) {
  ListenOptions options;
  double last = -1;
  options.progress = [&](double done) {
    EXPECT_GE(done, last);
    last = done;
    return true;
  };
  listen(kSamples / "demo_dnb.wav", options);
  EXPECT_DOUBLE_EQ(last, 1.0);
  options.progress = [](double) { return false; };
  EXPECT_THROW(listen(kSamples / "demo_dnb.wav", options), std::runtime_error);
}

}  // namespace
}  // namespace dancevo::song
