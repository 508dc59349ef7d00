#include "midi/metre_grid.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "common/errors.hpp"

namespace dancevo::midi {

namespace {

// Where one time signature holds: from its tick to the next one or the end of the song.
double signature_end(const MidiFile& song, std::size_t index) {
  const double song_end = static_cast<double>(song.end_tick);
  if (index + 1 < song.time_signatures.size()) {
    return std::min(song_end, static_cast<double>(song.time_signatures[index + 1].tick));
  }
  return song_end;
}

// How many multiples of `step` from `from` lie before `to`.
std::size_t count_before(double from, double to, double step) {
  if (to <= from) return 0;
  return static_cast<std::size_t>(std::ceil((to - from) / step));
}

void check_grid_size(const MidiFile& song, double count, const char* what) {
  if (count > static_cast<double>(kMaxGridPoints)) {
    throw InputError(song.source, "the song has " + std::to_string(static_cast<long long>(count)) +
                                      " " + what + ", more than the limit of " +
                                      std::to_string(kMaxGridPoints));
  }
}

// Calls visit(signature_index, k, tick) for the k-th point (from 0) of every
// signature's stretch, spaced `spacing(signature)` ticks apart, after checking
// the total count.
template <typename Spacing, typename Visit>
void walk_signature_grid(const MidiFile& song, Spacing spacing, const char* what, Visit visit) {
  double total = 0.0;
  for (std::size_t i = 0; i < song.time_signatures.size(); ++i) {
    const double from = static_cast<double>(song.time_signatures[i].tick);
    const double to = signature_end(song, i);
    if (to > from) total += std::ceil((to - from) / spacing(song.time_signatures[i]));
  }
  check_grid_size(song, total, what);
  for (std::size_t i = 0; i < song.time_signatures.size(); ++i) {
    const double from = static_cast<double>(song.time_signatures[i].tick);
    const double step = spacing(song.time_signatures[i]);
    const std::size_t count = count_before(from, signature_end(song, i), step);
    // k * step rather than a running sum, so that fractional spacings do not drift.
    for (std::size_t k = 0; k < count; ++k) visit(i, k, from + static_cast<double>(k) * step);
  }
}

}  // namespace

double ticks_per_bar(const TimeSignature& signature, std::uint16_t ticks_per_quarter) {
  return signature.quarters_per_bar() * ticks_per_quarter;
}

std::vector<BeatTime> beat_times(const MidiFile& song) {
  const double step = song.ticks_per_quarter;
  const std::size_t count = count_before(0.0, static_cast<double>(song.end_tick), step);
  check_grid_size(song, static_cast<double>(count), "quarter notes");
  std::vector<BeatTime> beats;
  beats.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double tick = static_cast<double>(k) * step;
    beats.push_back(BeatTime{k, tick, song.tempo_map.seconds_at(tick)});
  }
  return beats;
}

std::vector<BarTime> bar_times(const MidiFile& song) {
  std::vector<BarTime> bars;
  const auto per_bar = [&](const TimeSignature& s) {
    return ticks_per_bar(s, song.ticks_per_quarter);
  };
  walk_signature_grid(song, per_bar, "bars", [&](std::size_t signature, std::size_t, double tick) {
    bars.push_back(BarTime{bars.size() + 1, tick, song.tempo_map.seconds_at(tick),
                           song.time_signatures[signature]});
  });
  return bars;
}

std::vector<MetreBeatTime> metre_beat_times(const MidiFile& song) {
  std::vector<MetreBeatTime> beats;
  const auto per_beat = [&](const TimeSignature& s) {
    return 4.0 * song.ticks_per_quarter / s.denominator;
  };
  std::size_t bar_number = 0;
  walk_signature_grid(song, per_beat, "time-signature beats",
                      [&](std::size_t signature, std::size_t k, double tick) {
                        const std::size_t in_bar = k % song.time_signatures[signature].numerator;
                        if (in_bar == 0) ++bar_number;
                        beats.push_back(MetreBeatTime{bar_number, in_bar + 1, tick,
                                                      song.tempo_map.seconds_at(tick)});
                      });
  return beats;
}

std::size_t signature_index_at(const MidiFile& song, double tick) {
  const auto& signatures = song.time_signatures;
  const auto after = std::upper_bound(
      signatures.begin(), signatures.end(), tick,
      [](double t, const TimeSignature& s) { return t < static_cast<double>(s.tick); });
  return after == signatures.begin()
             ? 0
             : static_cast<std::size_t>(std::distance(signatures.begin(), after)) - 1;
}

double bar_phase(const MidiFile& song, std::size_t signature_index, double tick) {
  const auto& signature = song.time_signatures[signature_index];
  const double bars = (tick - static_cast<double>(signature.tick)) /
                      ticks_per_bar(signature, song.ticks_per_quarter);
  const double phase = bars - std::floor(bars);
  return phase >= 1.0 ? 0.0 : std::max(phase, 0.0);
}

}  // namespace dancevo::midi
