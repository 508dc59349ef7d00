#pragma once
// The song's beat and bar grid as data: where every quarter note, every beat of
// the time signature and every bar falls, in ticks and in seconds. The features
// sample the same grid; tests and the onset evaluation read these lists.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "midi/midi_file.hpp"

namespace dancevo::midi {

// More grid points than this raise InputError rather than fill memory: 24
// hours at about 700 quarter notes a minute.
inline constexpr std::size_t kMaxGridPoints = 1'000'000;

// Every quarter note from tick 0 (every ticks_per_quarter ticks), before the end of the song.
struct BeatTime {
  std::size_t index = 0;  // from 0
  double tick = 0.0;
  double seconds = 0.0;
};

// Every bar start. Bars run from each time signature's tick, so a signature
// that changes mid-bar starts a new (full) bar there: the grid restarts.
struct BarTime {
  std::size_t number = 0;  // from 1
  double tick = 0.0;
  double seconds = 0.0;
  TimeSignature signature;
};

// Every beat of the time signature's own note value (every eighth in 6/8).
struct MetreBeatTime {
  std::size_t bar_number = 0;   // from 1
  std::size_t beat_in_bar = 0;  // from 1
  double tick = 0.0;
  double seconds = 0.0;
};

std::vector<BeatTime> beat_times(const MidiFile& song);
std::vector<BarTime> bar_times(const MidiFile& song);
std::vector<MetreBeatTime> metre_beat_times(const MidiFile& song);

double ticks_per_bar(const TimeSignature& signature, std::uint16_t ticks_per_quarter);

// Index of the time signature in force at `tick` (the last one not after it).
std::size_t signature_index_at(const MidiFile& song, double tick);

// Where `tick` lies in its bar, in [0, 1): 0 on the bar line.
double bar_phase(const MidiFile& song, std::size_t signature_index, double tick);

}  // namespace dancevo::midi
