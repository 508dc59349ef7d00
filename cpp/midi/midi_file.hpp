#pragma once
// What the reader keeps of a Standard MIDI File: every channel message, the
// notes paired from them, and the merged tempo and time-signature maps, all on
// one song-wide tick axis (tracks of a type 1 file play together).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "midi/tempo_map.hpp"

namespace dancevo::midi {

struct TimeSignature {
  std::uint64_t tick = 0;
  std::uint8_t numerator = 4;
  std::uint8_t denominator = 4;  // the note value itself (4 = quarter, 8 = eighth), not its log2

  double quarters_per_bar() const noexcept { return numerator * 4.0 / denominator; }
};

// The high nibble of the status byte.
enum class MessageKind : std::uint8_t {
  note_off = 0x8,
  note_on = 0x9,
  poly_pressure = 0xA,
  control_change = 0xB,
  program_change = 0xC,
  channel_pressure = 0xD,
  pitch_bend = 0xE,
};

struct ChannelMessage {
  std::uint64_t tick = 0;
  double seconds = 0.0;
  std::uint16_t track = 0;  // counted from 0 here; error messages count from 1
  MessageKind kind = MessageKind::note_on;
  std::uint8_t channel = 0;  // 0..15; General MIDI drums are channel 9 (the tenth)
  std::uint8_t data1 = 0;    // key, controller, program, pressure or pitch-bend low 7 bits
  std::uint8_t data2 = 0;    // velocity, value or pitch-bend high 7 bits; 0 for one-byte messages
};

struct Note {
  std::uint16_t track = 0;
  std::uint8_t channel = 0;
  std::uint8_t key = 0;
  std::uint8_t velocity = 0;  // of the note-on, 1..127
  std::uint64_t start_tick = 0;
  std::uint64_t end_tick = 0;
  double start_seconds = 0.0;
  double end_seconds = 0.0;
  bool released = true;  // false when the file never released it: it then ends with its track
};

struct MidiFile {
  std::filesystem::path source;  // for error messages ("<memory>" or a name given with the bytes)
  int format = 1;                // 0 or 1
  std::uint16_t ticks_per_quarter = 96;
  std::size_t track_count = 0;
  TempoMap tempo_map;
  // Sorted by tick, the first at tick 0 (4/4 if the song gave none there); at
  // most one per tick (the last one given wins).
  std::vector<TimeSignature> time_signatures{TimeSignature{}};
  // Sorted by tick, ties in track order then file order. A note-on with
  // velocity 0 is kept as a note_off with velocity 0.
  std::vector<ChannelMessage> messages;
  std::vector<Note> notes;     // sorted by start tick, ties as messages
  std::uint64_t end_tick = 0;  // the latest end of track
  double end_seconds = 0.0;
};

}  // namespace dancevo::midi
