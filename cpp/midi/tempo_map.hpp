#pragma once
// Ticks to seconds and back through a song's tempo changes. A tempo change
// holds from its tick until the next one, so time is piecewise linear in ticks.
#include <cstdint>
#include <span>
#include <vector>

namespace dancevo::midi {

// The Standard MIDI File default when a song gives no tempo: 120 beats per minute.
inline constexpr std::uint32_t kDefaultMicrosecondsPerQuarter = 500000;

struct TempoChange {
  std::uint64_t tick = 0;
  std::uint32_t microseconds_per_quarter = kDefaultMicrosecondsPerQuarter;
};

class TempoMap {
 public:
  // 120 bpm at 96 ticks per quarter: only so that a default-made MidiFile is valid.
  TempoMap() : TempoMap(96, {}) {}

  // `changes` in any order, all with a tempo above 0 (the reader checks). When
  // two fall on the same tick the later one in the list wins, as a player would
  // apply them in order; the default tempo holds before the first change.
  TempoMap(std::uint16_t ticks_per_quarter, std::vector<TempoChange> changes);

  std::uint16_t ticks_per_quarter() const noexcept { return ticks_per_quarter_; }
  // Sorted by tick, the first one at tick 0 (the default if the song gave none).
  std::span<const TempoChange> changes() const noexcept { return changes_; }

  double seconds_at(double tick) const;
  // The inverse of seconds_at; negative seconds give tick 0.
  double tick_at(double seconds) const;

  // Index of the change in force at `tick` or `seconds`, for callers that walk
  // forward in time and want to avoid a search per step.
  std::size_t change_index_at_tick(double tick) const;
  std::size_t change_index_at_seconds(double seconds) const;
  double seconds_at(double tick, std::size_t change_index) const;
  double tick_at(double seconds, std::size_t change_index) const;

 private:
  std::uint16_t ticks_per_quarter_;
  std::vector<TempoChange> changes_;
  std::vector<double> change_seconds_;    // when each change happens
  std::vector<double> seconds_per_tick_;  // under each change
};

}  // namespace dancevo::midi
