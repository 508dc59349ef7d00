// The rhythm of a MIDI song: its quarter notes as beats, and a level from the
// notes sounding, worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "midi/midi_features.hpp"
#include "midi/midi_rhythm.hpp"
#include "midi/smf_reader.hpp"
#include "smf_builder.hpp"

namespace dancevo::midi {
namespace {

using testing::TrackBuilder;

// 120 bpm, 480 ticks a quarter: a full-velocity note from 1 s to 2 s, a
// half-velocity note from 1.5 s to 2 s, a 5 ms drum hit at 3 s, silence to 4 s.
MidiFile song() {
  TrackBuilder track;
  track.note_on(960, 0, 60, 127)
      .note_on(480, 0, 64, 64)
      .note_off(480, 0, 60)
      .note_off(0, 0, 64)
      .note_on(960, 9, 36, 127)
      .note_off(5, 9, 36)
      .note_on(955, 0, 10, 1)
      .note_off(0, 0, 10)
      .end_of_track(0);
  return parse_smf(testing::as_bytes(testing::smf(0, 480, {track})), "rhythm.mid");
}

std::size_t step_at(double seconds) { return static_cast<std::size_t>(seconds / kStepSeconds); }

TEST(MidiRhythm, BeatsAreTheQuarterNotes) {
  const MidiFile midi = song();
  const Rhythm rhythm = midi_rhythm(midi, midi_features(midi).steps());
  EXPECT_EQ(rhythm.beat_source, BeatSource::midi_grid);
  ASSERT_GE(rhythm.beats.size(), 8u);
  for (std::size_t i = 0; i < rhythm.beats.size(); ++i)
    EXPECT_DOUBLE_EQ(rhythm.beats[i], 0.5 * static_cast<double>(i));
}

TEST(MidiRhythm, LevelIsThePowerOfTheNotesSounding) {
  const MidiFile midi = song();
  const std::size_t steps = midi_features(midi).steps();
  const Rhythm rhythm = midi_rhythm(midi, steps);
  ASSERT_EQ(rhythm.level_db.size(), steps);
  EXPECT_EQ(rhythm.level_db[step_at(0.5)], kSilentLevelDb);
  EXPECT_NEAR(rhythm.level_db[step_at(1.2)], -12.0, 1e-4);  // one note at full velocity
  const double both = 10.0 * std::log10(1.0 + std::pow(64.0 / 127.0, 2.0)) - 12.0;
  EXPECT_NEAR(rhythm.level_db[step_at(1.7)], both, 1e-4);
  EXPECT_EQ(rhythm.level_db[step_at(2.5)], kSilentLevelDb);
  // The 5 ms drum hit rings for 0.1 s.
  EXPECT_NEAR(rhythm.level_db[step_at(3.05)], -12.0, 1e-4);
  EXPECT_EQ(rhythm.level_db[step_at(3.2)], kSilentLevelDb);
}

}  // namespace
}  // namespace dancevo::midi
