#include "midi/tempo_map.hpp"

#include <algorithm>
#include <iterator>

namespace dancevo::midi {

TempoMap::TempoMap(std::uint16_t ticks_per_quarter, std::vector<TempoChange> changes)
    : ticks_per_quarter_(ticks_per_quarter == 0 ? std::uint16_t{1} : ticks_per_quarter) {
  // Stable, so that among changes on one tick the list order survives and the last wins.
  std::stable_sort(changes.begin(), changes.end(),
                   [](const TempoChange& a, const TempoChange& b) { return a.tick < b.tick; });
  changes_.push_back(TempoChange{});
  for (const auto& change : changes) {
    if (change.tick == changes_.back().tick) {
      changes_.back() = change;
    } else {
      changes_.push_back(change);
    }
  }
  double seconds = 0.0;
  for (std::size_t i = 0; i < changes_.size(); ++i) {
    const double per_tick =
        changes_[i].microseconds_per_quarter / (1e6 * static_cast<double>(ticks_per_quarter_));
    if (i > 0) {
      seconds +=
          static_cast<double>(changes_[i].tick - changes_[i - 1].tick) * seconds_per_tick_[i - 1];
    }
    change_seconds_.push_back(seconds);
    seconds_per_tick_.push_back(per_tick);
  }
}

std::size_t TempoMap::change_index_at_tick(double tick) const {
  // The last change whose tick is not after `tick`.
  const auto after = std::upper_bound(
      changes_.begin(), changes_.end(), tick,
      [](double t, const TempoChange& change) { return t < static_cast<double>(change.tick); });
  return after == changes_.begin()
             ? 0
             : static_cast<std::size_t>(std::distance(changes_.begin(), after)) - 1;
}

std::size_t TempoMap::change_index_at_seconds(double seconds) const {
  const auto after = std::upper_bound(change_seconds_.begin(), change_seconds_.end(), seconds);
  return after == change_seconds_.begin()
             ? 0
             : static_cast<std::size_t>(std::distance(change_seconds_.begin(), after)) - 1;
}

double TempoMap::seconds_at(double tick, std::size_t change_index) const {
  const double from = static_cast<double>(changes_[change_index].tick);
  return change_seconds_[change_index] + (tick - from) * seconds_per_tick_[change_index];
}

double TempoMap::tick_at(double seconds, std::size_t change_index) const {
  const double from = static_cast<double>(changes_[change_index].tick);
  const double tick =
      from + (seconds - change_seconds_[change_index]) / seconds_per_tick_[change_index];
  return std::max(tick, 0.0);
}

double TempoMap::seconds_at(double tick) const {
  return seconds_at(tick, change_index_at_tick(tick));
}

double TempoMap::tick_at(double seconds) const {
  return tick_at(seconds, change_index_at_seconds(seconds));
}

}  // namespace dancevo::midi
