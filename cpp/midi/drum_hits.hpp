#pragma once
// Note-ons of chosen keys on one channel, as data: the kick and low-drum hits
// that the drums input follows and that the onset evaluation compares with.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "midi/midi_file.hpp"

namespace dancevo::midi {

// General MIDI puts percussion on the tenth channel, 9 counted from 0.
inline constexpr std::uint8_t kDrumChannel = 9;
// Acoustic bass drum and bass drum 1.
inline constexpr std::array<std::uint8_t, 2> kKickKeys{35, 36};
// The kicks and the three lowest toms (low floor 41, high floor 43, low 45):
// the drums whose energy sits where the audio's low bands listen.
inline constexpr std::array<std::uint8_t, 5> kLowDrumKeys{35, 36, 41, 43, 45};

struct NoteOnset {
  std::uint64_t tick = 0;
  double seconds = 0.0;
  std::uint16_t track = 0;
  std::uint8_t channel = 0;
  std::uint8_t key = 0;
  std::uint8_t velocity = 0;  // 1..127: velocity-0 note-ons are releases and never listed
};

// In time order (ties in track order).
std::vector<NoteOnset> note_onsets(const MidiFile& song, std::uint8_t channel,
                                   std::span<const std::uint8_t> keys);

inline std::vector<NoteOnset> kick_onsets(const MidiFile& song) {
  return note_onsets(song, kDrumChannel, kKickKeys);
}

}  // namespace dancevo::midi
