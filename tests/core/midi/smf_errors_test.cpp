// Bad input: every problem must raise InputError naming the file and saying
// exactly what is wrong, and no byte sequence may crash or hang the reader.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "common/errors.hpp"
#include "midi/smf_reader.hpp"
#include "smf_builder.hpp"

namespace dancevo::midi {
namespace {

using testing::Bytes;
using testing::TrackBuilder;

// The message of the InputError that parsing `bytes` as "bad.mid" raises, or
// a note that none was raised.
std::string error_of(const Bytes& bytes) {
  try {
    parse_smf(testing::as_bytes(bytes), "bad.mid");
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "bad.mid");
    EXPECT_EQ(std::string(error.what()), "bad.mid: " + error.problem());
    return error.what();
  }
  return "(no InputError)";
}

Bytes one_track_file(const TrackBuilder& track, int division = 96) {
  return testing::smf(0, division, {track});
}

TEST(SmfErrors, EmptyFile) { EXPECT_EQ(error_of({}), "bad.mid: empty file"); }

TEST(SmfErrors, NoMThdHeader) {
  EXPECT_EQ(error_of({'R', 'I', 'F', 'F', 0, 0, 0, 0}),
            "bad.mid: not a MIDI file (no MThd header)");
  EXPECT_EQ(error_of({'M', 'T'}), "bad.mid: not a MIDI file (no MThd header)");
}

TEST(SmfErrors, TruncatedHeader) {
  EXPECT_EQ(error_of({'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 1}),
            "bad.mid: file ends inside the MThd header (file has 10 bytes)");
  EXPECT_EQ(error_of(testing::chunk("MThd", {0, 0, 0, 1, 0})),
            "bad.mid: file ends inside the MThd header (file has 13 bytes)");
}

TEST(SmfErrors, HeaderLengthRunsPastTheFile) {
  Bytes file = testing::header(0, 1, 96);
  file[7] = 200;
  EXPECT_EQ(error_of(file),
            "bad.mid: MThd header length 200 runs past the end of the file (file has 14 bytes)");
}

TEST(SmfErrors, TrackChunkLengthRunsPastTheFile) {
  TrackBuilder first;
  first.end_of_track();
  TrackBuilder second;
  second.note_on(0, 0, 60, 100).end_of_track();
  Bytes file = testing::smf(1, 96, {first, second});
  // The second MTrk's length field is the 4 bytes after its tag.
  const std::size_t length_at = 14 + 8 + first.bytes().size() + 4;
  file[length_at + 2] = 0x13;  // 5000 = 0x1388
  file[length_at + 3] = 0x88;
  EXPECT_EQ(error_of(file),
            "bad.mid: track 2 chunk length 5000 runs past the end of the file (file "
            "has " +
                std::to_string(file.size()) + " bytes)");
}

TEST(SmfErrors, UnknownChunkLengthRunsPastTheFile) {
  const Bytes file =
      testing::concat({testing::header(0, 1, 96), Bytes{'J', 'U', 'N', 0x01, 0, 0, 1, 0}});
  EXPECT_EQ(error_of(file),
            "bad.mid: chunk 'JUN\\x01' at byte 14 length 256 runs past the end of "
            "the file (file has 22 bytes)");
}

TEST(SmfErrors, FewerTracksThanTheHeaderDeclares) {
  TrackBuilder track;
  track.end_of_track();
  Bytes file = testing::smf(1, 96, {track});
  file[11] = 3;
  EXPECT_EQ(error_of(file),
            "bad.mid: the header declares 3 tracks but the file ends after 1 (file "
            "has " +
                std::to_string(file.size()) + " bytes)");
  file.push_back('M');
  EXPECT_NE(error_of(file).find("file ends inside a chunk header at byte"), std::string::npos);
}

TEST(SmfErrors, TruncatedVariableLengthQuantity) {
  TrackBuilder track;
  track.note_on(0, 0, 60, 100).raw({0x81, 0x80});  // a delta time whose last byte is missing
  // Offset: 14 (MThd) + 8 (MTrk header) + 4 bytes of note-on.
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: truncated variable-length quantity (delta time) in track 1 at byte 26");
}

TEST(SmfErrors, OverlongVariableLengthQuantity) {
  TrackBuilder track;
  track.raw({0x81, 0x80, 0x80, 0x80, 0x00, 0xFF, 0x2F, 0x00});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: variable-length quantity (delta time) longer than 4 bytes in track 1 at "
            "byte 22");
}

TEST(SmfErrors, MetaLengthRunsPastTheTrack) {
  TrackBuilder track;
  track.raw({0x00, 0xFF, 0x01, 0x8F, 0x00, 'a', 'b'});  // length 1920 with 2 bytes left
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: meta event 0x01 length 1920 runs past the end of track 1 (event at byte 23, "
            "chunk ends at byte 29)");
}

TEST(SmfErrors, SysexLengthRunsPastTheTrack) {
  TrackBuilder track;
  track.raw({0x00, 0xF0, 0x7F, 0x01});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: sysex event length 127 runs past the end of track 1 (event at byte 23, "
            "chunk ends at byte 26)");
}

TEST(SmfErrors, MessageCutShortByTheEndOfTheTrack) {
  TrackBuilder track;
  track.raw({0x00, 0x90, 60});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: track 1 ends in the middle of a note-on message at byte 25");
}

TEST(SmfErrors, StatusByteWhereADataByteBelongs) {
  TrackBuilder track;
  track.raw({0x00, 0x90, 60, 0x80, 60, 0});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: track 1 at byte 25: expected a data byte of a note-on message, found 0x80");
}

TEST(SmfErrors, DataByteWithoutRunningStatus) {
  TrackBuilder track;
  track.event(0, {60, 100});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: track 1 at byte 23: data byte 0x3C where a status byte was expected (no "
            "running status in force)");
}

TEST(SmfErrors, SystemStatusThatDoesNotBelongInAFile) {
  TrackBuilder track;
  track.event(0, {0xF8});
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: track 1 at byte 23: status 0xF8 is not allowed in a MIDI file");
}

TEST(SmfErrors, Type2) {
  TrackBuilder track;
  track.end_of_track();
  EXPECT_EQ(error_of(testing::smf(2, 96, {track, track})),
            "bad.mid: MIDI type 2 is not supported (its tracks are independent songs)");
  EXPECT_EQ(error_of(testing::smf(7, 96, {track})),
            "bad.mid: unknown MIDI type 7 (only 0 and 1 are read)");
}

TEST(SmfErrors, Type0WithSeveralTracks) {
  TrackBuilder track;
  track.end_of_track();
  EXPECT_EQ(error_of(testing::smf(0, 96, {track, track})),
            "bad.mid: MIDI type 0 must have exactly 1 track, but the header declares 2");
}

TEST(SmfErrors, NoTracks) {
  EXPECT_EQ(error_of(testing::header(1, 0, 96)), "bad.mid: the MThd header declares 0 tracks");
}

TEST(SmfErrors, DivisionZero) {
  TrackBuilder track;
  track.end_of_track();
  EXPECT_EQ(error_of(one_track_file(track, 0)),
            "bad.mid: division is 0 (ticks per quarter note must be at least 1)");
}

TEST(SmfErrors, SmpteDivisionIsRejectedClearly) {
  TrackBuilder track;
  track.end_of_track();
  // 0xE7 = -25: 25 frames per second, 40 ticks per frame.
  EXPECT_EQ(error_of(one_track_file(track, 0xE728)),
            "bad.mid: SMPTE time division (25 frames per second, 40 ticks per frame) is not "
            "supported: only ticks per quarter note");
}

TEST(SmfErrors, HugeDeltaTimeMakesTooLongASong) {
  TrackBuilder track;
  // The largest delta time there is, at 96 ticks a quarter and 120 bpm: 388 hours.
  track.note_on(0, 0, 60, 100).note_off(0x0FFFFFFF, 0, 60).end_of_track();
  EXPECT_EQ(error_of(one_track_file(track)),
            "bad.mid: the song lasts 1398101.3 s (388.4 hours, ends at tick 268435455), more than "
            "the 24-hour limit");
}

TEST(SmfErrors, ManyHugeDeltaTimesAddUpWithoutOverflow) {
  TrackBuilder track;
  for (int i = 0; i < 1000; ++i) track.event(0x0FFFFFFF, {0xFF, 0x01, 0x00});
  const std::string message = error_of(one_track_file(track, 0x7FFF));
  EXPECT_NE(message.find("ends at tick 268435455000), more than the 24-hour limit"),
            std::string::npos)
      << message;
}

TEST(SmfErrors, BadTempoAndTimeSignatureEvents) {
  TrackBuilder zero_tempo;
  zero_tempo.tempo(0, 0);
  EXPECT_EQ(error_of(one_track_file(zero_tempo)),
            "bad.mid: tempo of 0 microseconds per quarter note in track 1 at byte 23");
  TrackBuilder short_tempo;
  short_tempo.meta(0, 0x51, {1, 2});
  EXPECT_EQ(error_of(one_track_file(short_tempo)),
            "bad.mid: tempo event in track 1 at byte 23 has length 2 (must be 3)");
  TrackBuilder zero_numerator;
  zero_numerator.time_signature(0, 0, 2);
  EXPECT_EQ(error_of(one_track_file(zero_numerator)),
            "bad.mid: time signature with numerator 0 in track 1 at byte 23");
  TrackBuilder tiny_denominator;
  tiny_denominator.time_signature(0, 4, 9);
  EXPECT_EQ(error_of(one_track_file(tiny_denominator)),
            "bad.mid: time signature denominator 2^9 in track 1 at byte 23 is too small a note "
            "value (at most 2^7 = 128)");
  TrackBuilder short_signature;
  short_signature.meta(0, 0x58, {4, 2});
  EXPECT_EQ(error_of(one_track_file(short_signature)),
            "bad.mid: time signature event in track 1 at byte 23 has length 2 (must be 4)");
}

TEST(SmfErrors, ReadingAPathNamesIt) {
  const auto missing = std::filesystem::temp_directory_path() / "dancevo-no-such-file.mid";
  try {
    read_smf(missing);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), missing);
    EXPECT_EQ(error.problem(), "cannot open: no such file");
  }
  try {
    read_smf(std::filesystem::temp_directory_path());
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.problem(), "is a directory, not a MIDI file");
  }
}

TEST(SmfErrors, ReadingAPathParsesItsBytes) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dancevo-midi-test-" + std::to_string(std::random_device{}()) + ".mid");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(
        "MThd\0\0\0\x06\0\0\0\x01\0\x60"
        "MTrk\0\0\0\x04\0\xFF\x2F\0",
        26);
  }
  const MidiFile song = read_smf(path);
  std::filesystem::remove(path);
  EXPECT_EQ(song.source, path);
  EXPECT_EQ(song.ticks_per_quarter, 96);
  EXPECT_EQ(song.track_count, 1u);
  EXPECT_EQ(song.end_tick, 0u);
}

// Every prefix of a good file and many corrupted copies: each must either
// parse or raise InputError (run under the sanitizers to catch out-of-bounds reads).
TEST(SmfErrors, NoPrefixOrCorruptionCrashes) {
  TrackBuilder conductor;
  conductor.tempo(0, 400000).time_signature(0, 6, 3).meta(10, 0x03, {'x', 'y'}).end_of_track(500);
  TrackBuilder music;
  music.note_on(0, 9, 36, 100).event(20, {36, 0}).sysex(0, {1, 2, 0xF7});
  music.event(30, {0xE0, 0, 64}).note_on(0x3FFF, 0, 70, 1).end_of_track();
  const Bytes good = testing::smf(1, 120, {conductor, music});
  ASSERT_NO_THROW(parse_smf(testing::as_bytes(good), "good.mid"));

  auto survives = [](const Bytes& bytes) {
    try {
      parse_smf(testing::as_bytes(bytes), "bad.mid");
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "bad.mid");
      EXPECT_FALSE(error.problem().empty());
    }
  };
  for (std::size_t size = 0; size < good.size(); ++size) {
    survives(Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(size)));
  }
  std::mt19937 random(12345);
  std::uniform_int_distribution<std::size_t> position(0, good.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  for (int trial = 0; trial < 5000; ++trial) {
    Bytes corrupt = good;
    for (int flips = 1 + trial % 4; flips > 0; --flips) {
      corrupt[position(random)] = static_cast<std::uint8_t>(value(random));
    }
    survives(corrupt);
  }
}

}  // namespace
}  // namespace dancevo::midi
