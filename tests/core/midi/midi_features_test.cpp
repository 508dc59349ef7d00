// The four MIDI inputs, checked against formulas evaluated here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/errors.hpp"
#include "common/input_matrix.hpp"
#include "midi/midi_features.hpp"
#include "midi/smf_reader.hpp"
#include "smf_builder.hpp"

namespace dancevo::midi {
namespace {

using testing::TrackBuilder;

constexpr std::size_t kBeat = 0, kMeasure = 1, kSong = 2, kDrums = 3;

MidiFile parse(const std::vector<TrackBuilder>& tracks, int division = 480) {
  return parse_smf(testing::as_bytes(testing::smf(tracks.size() == 1 ? 0 : 1, division, tracks)),
                   "features.mid");
}

double peak_at_zero(double cycles) { return 0.5 + 0.5 * std::cos(2.0 * std::numbers::pi * cycles); }

float at(const InputMatrix& m, std::size_t step, std::size_t column) { return m.row(step)[column]; }

TEST(MidiFeatures, ShapeNamesAndRange) {
  TrackBuilder track;
  track.note_on(0, 9, 36, 127).note_on(100, 9, 41, 90).note_on(300, 0, 60, 100);
  track.end_of_track(480 * 10 - 400);
  const MidiFile song = parse({track});
  const InputMatrix m = midi_features(song);
  EXPECT_EQ(m.kind, InputKind::midi);
  EXPECT_DOUBLE_EQ(m.step_seconds, kStepSeconds);
  EXPECT_EQ(m.names, (std::vector<std::string>{"beat", "measure", "song", "drums"}));
  // 10 quarters of 0.5 s = 5 s; the last step starts before the end.
  EXPECT_EQ(m.steps(), static_cast<std::size_t>(std::ceil(5.0 / kStepSeconds)));
  EXPECT_LT(static_cast<double>(m.steps() - 1) * kStepSeconds, song.end_seconds);
  EXPECT_GE(m.seconds(), song.end_seconds);
  for (const float v : m.values) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(MidiFeatures, BeatFollowsATempoChange) {
  TrackBuilder track;
  // 120 bpm for 4 quarters (2 s), then 75 bpm (800000 us) for 4 more (3.2 s).
  track.tempo(1920, 800000).end_of_track(1920);
  const InputMatrix m = midi_features(parse({track}));
  for (std::size_t step = 0; step < m.steps(); ++step) {
    const double t = static_cast<double>(step) * kStepSeconds;
    const double quarters = t < 2.0 ? t / 0.5 : 4.0 + (t - 2.0) / 0.8;
    ASSERT_NEAR(at(m, step, kBeat), peak_at_zero(quarters), 1e-5) << step;
    // 4/4: a bar is four quarters from tick 0.
    ASSERT_NEAR(at(m, step, kMeasure), peak_at_zero(quarters / 4.0), 1e-5) << step;
  }
  // On a beat the input is 1 and between beats 0: step 43 starts at 0.998 s,
  // 2 ms before the third beat; step 11 at 0.255 s, near the half beat.
  EXPECT_GT(at(m, 43, kBeat), 0.999f);
  EXPECT_LT(at(m, 11, kBeat), 0.01f);
}

TEST(MidiFeatures, SixEightMeasureLastsThreeQuarters) {
  TrackBuilder track;
  track.time_signature(0, 6, 3).end_of_track(480 * 12);
  const InputMatrix m = midi_features(parse({track}));
  for (std::size_t step = 0; step < m.steps(); ++step) {
    const double t = static_cast<double>(step) * kStepSeconds;
    // 6 eighths = 3 quarters = 1.5 s at 120 bpm.
    ASSERT_NEAR(at(m, step, kMeasure), peak_at_zero(t / 1.5), 1e-5) << step;
    ASSERT_NEAR(at(m, step, kBeat), peak_at_zero(t / 0.5), 1e-5) << step;
  }
}

TEST(MidiFeatures, MeasureRestartsAtAMidBarSignatureChange) {
  TrackBuilder track;
  // 4/4 for 6 quarters (3 s, a bar and a half), then 2/4 (bars of 1 s).
  track.time_signature(0, 4, 2).time_signature(480 * 6, 2, 2).end_of_track(480 * 8);
  const InputMatrix m = midi_features(parse({track}));
  for (std::size_t step = 0; step < m.steps(); ++step) {
    const double t = static_cast<double>(step) * kStepSeconds;
    const double bars = t < 3.0 ? t / 2.0 : (t - 3.0) / 1.0;
    ASSERT_NEAR(at(m, step, kMeasure), peak_at_zero(bars), 1e-5) << step;
  }
}

TEST(MidiFeatures, SongIsOneSlowCycleOverTheWholeSong) {
  TrackBuilder track;
  track.end_of_track(480 * 20);  // 10 s
  const InputMatrix m = midi_features(parse({track}));
  EXPECT_FLOAT_EQ(at(m, 0, kSong), 1.0f);
  for (std::size_t step = 0; step < m.steps(); ++step) {
    const double t = static_cast<double>(step) * kStepSeconds;
    ASSERT_NEAR(at(m, step, kSong), peak_at_zero(t / 10.0), 1e-6) << step;
  }
  EXPECT_LT(at(m, static_cast<std::size_t>(5.0 / kStepSeconds), kSong), 0.001f);
}

TEST(MidiFeatures, NoDrumTrackMeansSilentDrums) {
  TrackBuilder melody;
  // Kick and tom keys, but on channel 0: not drums.
  melody.note_on(0, 0, 36, 127).note_off(240, 0, 36).note_on(0, 0, 45, 127).end_of_track(2000);
  TrackBuilder hats;
  hats.note_on(0, 9, 42, 127).note_on(240, 9, 38, 127).end_of_track(2000);  // hi-hat, snare
  const InputMatrix m = midi_features(parse({melody, hats}));
  ASSERT_GT(m.steps(), 0u);
  for (std::size_t step = 0; step < m.steps(); ++step) ASSERT_EQ(at(m, step, kDrums), 0.0f);
}

TEST(MidiFeatures, DrumHitsDecayByGEachStep) {
  TrackBuilder drums;
  // A full-velocity kick at 0 s, then a soft low tom at 1 s (tick 960).
  drums.note_on(0, 9, 36, 127).note_on(960, 9, 41, 64).end_of_track(960);
  const InputMatrix m = midi_features(parse({drums}));
  EXPECT_FLOAT_EQ(at(m, 0, kDrums), 1.0f);
  EXPECT_FLOAT_EQ(at(m, 1, kDrums), 0.8f);
  EXPECT_FLOAT_EQ(at(m, 2, kDrums), 0.64f);
  const auto tom_step = static_cast<std::size_t>(1.0 / kStepSeconds);  // 1 s lies in step 43
  ASSERT_EQ(tom_step, 43u);
  EXPECT_NEAR(at(m, tom_step, kDrums), 64.0 / 127.0, 1e-6);
  EXPECT_NEAR(at(m, tom_step + 1, kDrums), 0.8 * 64.0 / 127.0, 1e-6);
  EXPECT_NEAR(at(m, tom_step - 1, kDrums), std::pow(0.8, 42), 1e-6);

  MidiFeatureParams slower;
  slower.drum_decay = 0.5;
  slower.drum_keys = {41};  // the tom only
  const InputMatrix tom_only = midi_features(parse({drums}), slower);
  EXPECT_EQ(at(tom_only, 0, kDrums), 0.0f);
  EXPECT_NEAR(at(tom_only, tom_step + 1, kDrums), 0.5 * 64.0 / 127.0, 1e-6);
}

TEST(MidiFeatures, SimultaneousHitsTakeTheLoudestAndADecayingOneIsOverridden) {
  TrackBuilder drums;
  // Kick 60 and tom 100 together in step 0, a kick of 127 at 25 ms (step 1) and
  // a soft one at 50 ms (step 2) that the decaying level still exceeds.
  drums.note_on(0, 9, 36, 60).note_on(0, 9, 43, 100).note_on(24, 9, 35, 127);
  drums.note_on(24, 9, 36, 20).end_of_track(960);
  const InputMatrix m = midi_features(parse({drums}));
  EXPECT_NEAR(at(m, 0, kDrums), 100.0 / 127.0, 1e-6);
  EXPECT_FLOAT_EQ(at(m, 1, kDrums), 1.0f);
  EXPECT_FLOAT_EQ(at(m, 2, kDrums), 0.8f);
  EXPECT_FLOAT_EQ(at(m, 3, kDrums), 0.64f);
}

TEST(MidiFeatures, ASongOfNoLengthIsRejected) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 100).end_of_track();
  try {
    midi_features(parse({track}));
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "features.mid: the song lasts 0 seconds (it ends at tick 0): nothing to dance to");
  }
}

TEST(MidiFeatures, ParametersOutOfRangeAreRejected) {
  TrackBuilder track;
  track.end_of_track(480);
  const MidiFile song = parse({track});
  MidiFeatureParams params;
  params.drum_decay = 1.0;
  EXPECT_THROW(midi_features(song, params), std::invalid_argument);
  params.drum_decay = -0.1;
  EXPECT_THROW(midi_features(song, params), std::invalid_argument);
  params = {};
  params.drum_channel = 16;
  EXPECT_THROW(midi_features(song, params), std::invalid_argument);
  params = {};
  params.drum_keys = {200};
  EXPECT_THROW(midi_features(song, params), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::midi
