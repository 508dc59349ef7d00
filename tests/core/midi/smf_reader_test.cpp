// The reader on good files built by hand: what it keeps, what it skips.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "midi/smf_reader.hpp"
#include "smf_builder.hpp"

namespace dancevo::midi {
namespace {

using testing::Bytes;
using testing::TrackBuilder;

MidiFile parse(const Bytes& bytes) { return parse_smf(testing::as_bytes(bytes), "test.mid"); }

TEST(SmfBuilder, WritesVariableLengthQuantitiesAsTheStandardShowsThem) {
  EXPECT_EQ(testing::vlq(0x00), (Bytes{0x00}));
  EXPECT_EQ(testing::vlq(0x7F), (Bytes{0x7F}));
  EXPECT_EQ(testing::vlq(0x80), (Bytes{0x81, 0x00}));
  EXPECT_EQ(testing::vlq(0x2000), (Bytes{0xC0, 0x00}));
  EXPECT_EQ(testing::vlq(0x3FFF), (Bytes{0xFF, 0x7F}));
  EXPECT_EQ(testing::vlq(0x4000), (Bytes{0x81, 0x80, 0x00}));
  EXPECT_EQ(testing::vlq(0x0FFFFFFF), (Bytes{0xFF, 0xFF, 0xFF, 0x7F}));
}

TEST(SmfReader, ReadsHeaderNotesAndDefaultTempo) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 100).note_off(96, 0, 60).note_on(0, 0, 64, 90).note_off(192, 0, 64);
  track.end_of_track(96);
  const MidiFile song = parse(testing::smf(0, 96, {track}));

  EXPECT_EQ(song.source, "test.mid");
  EXPECT_EQ(song.format, 0);
  EXPECT_EQ(song.ticks_per_quarter, 96);
  EXPECT_EQ(song.track_count, 1u);
  EXPECT_EQ(song.end_tick, 384u);
  // No tempo event: 500000 us a quarter, so 384 ticks at 96 a quarter are 2 s.
  EXPECT_DOUBLE_EQ(song.end_seconds, 2.0);
  ASSERT_EQ(song.tempo_map.changes().size(), 1u);
  EXPECT_EQ(song.tempo_map.changes()[0].microseconds_per_quarter, 500000u);
  ASSERT_EQ(song.time_signatures.size(), 1u);
  EXPECT_EQ(song.time_signatures[0].numerator, 4);
  EXPECT_EQ(song.time_signatures[0].denominator, 4);

  ASSERT_EQ(song.notes.size(), 2u);
  EXPECT_EQ(song.notes[0].key, 60);
  EXPECT_EQ(song.notes[0].velocity, 100);
  EXPECT_EQ(song.notes[0].start_tick, 0u);
  EXPECT_EQ(song.notes[0].end_tick, 96u);
  EXPECT_DOUBLE_EQ(song.notes[0].end_seconds, 0.5);
  EXPECT_EQ(song.notes[1].key, 64);
  EXPECT_EQ(song.notes[1].start_tick, 96u);
  EXPECT_EQ(song.notes[1].end_tick, 288u);
  EXPECT_DOUBLE_EQ(song.notes[1].start_seconds, 0.5);
  EXPECT_DOUBLE_EQ(song.notes[1].end_seconds, 1.5);
  EXPECT_TRUE(song.notes[1].released);
  EXPECT_EQ(song.messages.size(), 4u);
}

TEST(SmfReader, NoteOnWithVelocityZeroIsARelease) {
  TrackBuilder track;
  track.note_on(0, 3, 50, 80).note_on(48, 3, 50, 0).end_of_track();
  const MidiFile song = parse(testing::smf(0, 96, {track}));
  ASSERT_EQ(song.notes.size(), 1u);
  EXPECT_EQ(song.notes[0].end_tick, 48u);
  EXPECT_TRUE(song.notes[0].released);
  ASSERT_EQ(song.messages.size(), 2u);
  EXPECT_EQ(song.messages[1].kind, MessageKind::note_off);
  EXPECT_EQ(song.messages[1].channel, 3);
}

TEST(SmfReader, RunningStatusRepeatsTheLastChannelStatus) {
  TrackBuilder track;
  // One 0x99 status, then three more note-ons and their releases (velocity 0)
  // as bare data bytes; a meta event in between does not cancel it.
  track.event(0, {0x99, 36, 100}).event(0, {42, 70}).event(24, {36, 0});
  track.meta(0, 0x01, {'h', 'i'});
  track.event(24, {42, 0}).event(24, {38, 90}).event(24, {38, 0});
  track.event(0, {0xC1, 5}).event(0, {7});  // one-byte program changes under running status
  track.end_of_track();
  const MidiFile song = parse(testing::smf(0, 96, {track}));

  ASSERT_EQ(song.notes.size(), 3u);
  EXPECT_EQ(song.notes[0].key, 36);
  EXPECT_EQ(song.notes[0].channel, 9);
  EXPECT_EQ(song.notes[0].end_tick, 24u);
  EXPECT_EQ(song.notes[1].key, 42);
  EXPECT_EQ(song.notes[1].velocity, 70);
  EXPECT_EQ(song.notes[1].end_tick, 48u);
  EXPECT_EQ(song.notes[2].key, 38);
  EXPECT_EQ(song.notes[2].start_tick, 72u);
  EXPECT_EQ(song.notes[2].end_tick, 96u);
  ASSERT_EQ(song.messages.size(), 8u);
  EXPECT_EQ(song.messages[6].kind, MessageKind::program_change);
  EXPECT_EQ(song.messages[7].kind, MessageKind::program_change);
  EXPECT_EQ(song.messages[7].channel, 1);
  EXPECT_EQ(song.messages[7].data1, 7);
}

TEST(SmfReader, KeepsEveryKindOfChannelMessage) {
  TrackBuilder track;
  track.event(0, {0x80, 1, 2}).event(0, {0x91, 3, 4}).event(0, {0xA2, 5, 6});
  track.event(0, {0xB3, 7, 8}).event(0, {0xC4, 9}).event(0, {0xD5, 10}).event(0, {0xE6, 11, 12});
  track.end_of_track();
  const MidiFile song = parse(testing::smf(0, 96, {track}));
  ASSERT_EQ(song.messages.size(), 7u);
  const MessageKind kinds[] = {MessageKind::note_off,       MessageKind::note_on,
                               MessageKind::poly_pressure,  MessageKind::control_change,
                               MessageKind::program_change, MessageKind::channel_pressure,
                               MessageKind::pitch_bend};
  const std::uint8_t data1[] = {1, 3, 5, 7, 9, 10, 11};
  const std::uint8_t data2[] = {2, 4, 6, 8, 0, 0, 12};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(song.messages[i].kind, kinds[i]) << i;
    EXPECT_EQ(song.messages[i].channel, i) << i;
    EXPECT_EQ(song.messages[i].data1, data1[i]) << i;
    EXPECT_EQ(song.messages[i].data2, data2[i]) << i;
  }
}

TEST(SmfReader, SkipsSysexUnknownMetaAndUnknownChunks) {
  TrackBuilder plain;
  plain.note_on(0, 0, 60, 100).note_off(96, 0, 60).tempo(0, 400000).end_of_track(96);

  TrackBuilder noisy;
  noisy.sysex(0, {0x7E, 0x7F, 0x09, 0x01, 0xF7}).note_on(0, 0, 60, 100);
  noisy.meta(0, 0x7F, {1, 2, 3, 4, 5}).meta(0, 0x03, {'S', 'o', 'n', 'g'});
  noisy.event(0, {0xF7, 0x02, 0xF3, 0x01});  // an escape packet of raw bytes
  noisy.note_off(96, 0, 60).tempo(0, 400000).meta(0, 0x59, {0xFE, 0});
  noisy.end_of_track(96);
  const Bytes noisy_file =
      testing::concat({testing::header(1, 1, 96), testing::chunk("XFIH", {1, 2, 3}),
                       testing::chunk("MTrk", noisy.bytes()), testing::chunk("junk", {})});

  const MidiFile expected = parse(testing::smf(1, 96, {plain}));
  const MidiFile song = parse(noisy_file);
  ASSERT_EQ(song.messages.size(), expected.messages.size());
  ASSERT_EQ(song.notes.size(), 1u);
  EXPECT_EQ(song.notes[0].end_tick, expected.notes[0].end_tick);
  EXPECT_EQ(song.end_tick, expected.end_tick);
  EXPECT_DOUBLE_EQ(song.end_seconds, expected.end_seconds);
  EXPECT_EQ(song.tempo_map.changes().size(), 2u);
}

TEST(SmfReader, MergesTempoAndTimeSignaturesFromAllTracks) {
  TrackBuilder conductor;
  conductor.time_signature(0, 3, 2).end_of_track(960);
  TrackBuilder music;
  // A tempo change in a music track still counts, as many players do.
  music.note_on(0, 0, 60, 100).tempo(480, 250000).note_off(480, 0, 60).end_of_track();
  const MidiFile song = parse(testing::smf(1, 480, {conductor, music}));
  EXPECT_EQ(song.track_count, 2u);
  ASSERT_EQ(song.tempo_map.changes().size(), 2u);
  EXPECT_EQ(song.tempo_map.changes()[1].tick, 480u);
  ASSERT_EQ(song.time_signatures.size(), 1u);
  EXPECT_EQ(song.time_signatures[0].numerator, 3);
  // 480 ticks at 0.5 s, then 480 at 0.25 s: the note ends at 0.75 s.
  EXPECT_DOUBLE_EQ(song.notes[0].end_seconds, 0.75);
  EXPECT_EQ(song.notes[0].track, 1);
  EXPECT_DOUBLE_EQ(song.end_seconds, 0.75);
}

TEST(SmfReader, TheLaterOfTwoTempoOrSignatureEventsOnOneTickWins) {
  TrackBuilder track;
  track.tempo(0, 1000000).tempo(0, 250000).time_signature(0, 2, 2).time_signature(0, 5, 3);
  track.end_of_track(96);
  const MidiFile song = parse(testing::smf(0, 96, {track}));
  ASSERT_EQ(song.tempo_map.changes().size(), 1u);
  EXPECT_EQ(song.tempo_map.changes()[0].microseconds_per_quarter, 250000u);
  ASSERT_EQ(song.time_signatures.size(), 1u);
  EXPECT_EQ(song.time_signatures[0].numerator, 5);
  EXPECT_EQ(song.time_signatures[0].denominator, 8);
}

TEST(SmfReader, Type0AndType1OfTheSameMusicAgree) {
  // Type 0: tempo, metre, melody on channel 0 and a kick on channel 9, interleaved.
  TrackBuilder single;
  single.tempo(0, 600000).time_signature(0, 3, 2).note_on(0, 0, 60, 100).note_on(0, 9, 36, 120);
  single.note_off(48, 9, 36).note_off(48, 0, 60).tempo(0, 300000).note_on(0, 0, 62, 90);
  single.note_on(0, 9, 36, 110).note_off(96, 9, 36).note_off(96, 0, 62).end_of_track(96);

  TrackBuilder conductor;
  conductor.tempo(0, 600000).time_signature(0, 3, 2).tempo(96, 300000).end_of_track();
  TrackBuilder melody;
  melody.note_on(0, 0, 60, 100).note_off(96, 0, 60).note_on(0, 0, 62, 90).note_off(192, 0, 62);
  melody.end_of_track(96);
  TrackBuilder drums;
  drums.note_on(0, 9, 36, 120).note_off(48, 9, 36).note_on(48, 9, 36, 110).note_off(96, 9, 36);
  drums.end_of_track();

  const MidiFile a = parse(testing::smf(0, 96, {single}));
  const MidiFile b = parse(testing::smf(1, 96, {conductor, melody, drums}));
  EXPECT_EQ(a.end_tick, b.end_tick);
  EXPECT_DOUBLE_EQ(a.end_seconds, b.end_seconds);
  ASSERT_EQ(a.tempo_map.changes().size(), b.tempo_map.changes().size());
  ASSERT_EQ(a.notes.size(), b.notes.size());
  auto sorted = [](std::vector<Note> notes) {
    std::stable_sort(notes.begin(), notes.end(), [](const Note& x, const Note& y) {
      return std::tie(x.start_tick, x.channel, x.key) < std::tie(y.start_tick, y.channel, y.key);
    });
    return notes;
  };
  const auto notes_a = sorted(a.notes);
  const auto notes_b = sorted(b.notes);
  for (std::size_t i = 0; i < notes_a.size(); ++i) {
    EXPECT_EQ(notes_a[i].key, notes_b[i].key) << i;
    EXPECT_EQ(notes_a[i].channel, notes_b[i].channel) << i;
    EXPECT_EQ(notes_a[i].velocity, notes_b[i].velocity) << i;
    EXPECT_EQ(notes_a[i].end_tick, notes_b[i].end_tick) << i;
    EXPECT_DOUBLE_EQ(notes_a[i].start_seconds, notes_b[i].start_seconds) << i;
    EXPECT_DOUBLE_EQ(notes_a[i].end_seconds, notes_b[i].end_seconds) << i;
  }
}

TEST(SmfReader, NotesNeverReleasedEndWithTheirTrack) {
  TrackBuilder held;
  held.note_on(0, 0, 60, 100).note_on(10, 0, 64, 100).note_off(10, 0, 64).end_of_track(300);
  TrackBuilder longer;
  longer.end_of_track(1000);
  const MidiFile song = parse(testing::smf(1, 100, {held, longer}));
  ASSERT_EQ(song.notes.size(), 2u);
  EXPECT_FALSE(song.notes[0].released);
  EXPECT_EQ(song.notes[0].end_tick, 320u);  // its own track's end, not the song's
  EXPECT_TRUE(song.notes[1].released);
  EXPECT_EQ(song.end_tick, 1000u);
}

TEST(SmfReader, OverlappingNotesOnOneKeyReleaseOldestFirst) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 10).note_on(10, 0, 60, 20).note_off(10, 0, 60).note_off(10, 0, 60);
  track.note_off(10, 0, 60);  // a stray release: ignored
  track.end_of_track();
  const MidiFile song = parse(testing::smf(0, 96, {track}));
  ASSERT_EQ(song.notes.size(), 2u);
  EXPECT_EQ(song.notes[0].velocity, 10);
  EXPECT_EQ(song.notes[0].end_tick, 20u);
  EXPECT_EQ(song.notes[1].velocity, 20);
  EXPECT_EQ(song.notes[1].end_tick, 30u);
}

TEST(SmfReader, ThousandsOfOverlappingNotesOnOneKeyPairInOrder) {
  TrackBuilder track;
  constexpr int kNotes = 50000;
  for (int i = 0; i < kNotes; ++i) track.note_on(1, 0, 60, 1 + i % 127);
  for (int i = 0; i < kNotes; ++i) track.note_off(1, 0, 60);
  const MidiFile song = parse(testing::smf(0, 96, {track.end_of_track()}));
  ASSERT_EQ(song.notes.size(), static_cast<std::size_t>(kNotes));
  for (int i = 0; i < kNotes; i += 997) {
    EXPECT_EQ(song.notes[i].start_tick, static_cast<std::uint64_t>(i + 1));
    EXPECT_EQ(song.notes[i].end_tick, static_cast<std::uint64_t>(kNotes + i + 1));
  }
}

TEST(SmfReader, ATrackWithoutEndOfTrackEndsAtItsLastEvent) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 100).note_off(200, 0, 60);
  const MidiFile song = parse(testing::smf(0, 100, {track}));
  EXPECT_EQ(song.end_tick, 200u);
}

TEST(SmfReader, IgnoresEventsAfterEndOfTrackAndBytesAfterTheLastTrack) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 100).end_of_track(50).note_off(5000, 0, 60).raw({0x00, 0xFF});
  const Bytes file = testing::concat({testing::smf(0, 100, {track}), Bytes{0x00, 0x00, 0x01}});
  const MidiFile song = parse(file);
  EXPECT_EQ(song.end_tick, 50u);
  EXPECT_EQ(song.messages.size(), 1u);
  EXPECT_FALSE(song.notes[0].released);
}

TEST(SmfReader, AcceptsALongerHeaderChunk) {
  TrackBuilder track;
  track.end_of_track(96);
  const Bytes file = testing::concat({testing::chunk("MThd", {0, 0, 0, 1, 0, 96, 0xAB, 0xCD}),
                                      testing::chunk("MTrk", track.bytes())});
  EXPECT_EQ(parse(file).end_tick, 96u);
}

}  // namespace
}  // namespace dancevo::midi
