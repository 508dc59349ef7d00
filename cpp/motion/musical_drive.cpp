#include "motion/musical_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancevo::motion {

namespace {

constexpr double kDefaultBeatSeconds = 0.5;  // 120 bpm when a song has no beats

// The mean of values[i - w/2 .. i + w - w/2) within the song, for every i.
std::vector<double> centred_mean(std::span<const double> values, std::size_t window) {
  const std::size_t n = values.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + values[i];
  std::vector<double> mean(n);
  const std::size_t before = window / 2, after = window - before;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i > before ? i - before : 0;
    const std::size_t hi = std::min(n, i + after);
    mean[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return mean;
}

std::size_t steps_in(double seconds, double step_seconds) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(seconds / step_seconds)));
}

// The value below which `percent` of `values` lie (nearest rank, on a copy).
double percentile(std::vector<double> values, double percent) {
  const auto rank = static_cast<std::size_t>(
      std::lround(percent / 100.0 * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

void check(const MusicalParameters& parameters) {
  if (const auto problem = find_musical_problem(parameters))
    throw std::invalid_argument("musical motion: " + *problem);
}

}  // namespace

std::vector<double> loudness_drive(std::span<const float> level_db, double step_seconds,
                                   const MusicalParameters& p) {
  check(p);
  const std::size_t n = level_db.size();
  std::vector<double> power(n);
  for (std::size_t i = 0; i < n; ++i) power[i] = std::pow(10.0, level_db[i] / 10.0);
  const std::vector<double> mean = centred_mean(power, steps_in(p.loudness_window, step_seconds));
  std::vector<double> level(n), heard;
  for (std::size_t i = 0; i < n; ++i) {
    level[i] = 10.0 * std::log10(std::max(mean[i], 1e-30));
    if (level[i] > p.silence_below_db) heard.push_back(level[i]);
  }
  std::vector<double> drive(n, 0.0);
  if (heard.empty()) return drive;
  const double quiet = percentile(heard, p.quiet_percentile);
  const double loud = percentile(heard, p.loud_percentile);
  const double span = std::max(loud - quiet, p.min_dynamic_range_db);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(level[i] > p.silence_below_db)) continue;
    const double rise = (level[i] - (loud - span)) / span;
    drive[i] = std::clamp(p.quiet_drive + (1.0 - p.quiet_drive) * rise, 0.0, p.loudest_drive);
  }
  return drive;
}

BeatClock beat_clock(std::span<const double> beats, std::size_t steps, double step_seconds) {
  BeatClock clock{std::vector<double>(steps), std::vector<double>(steps)};
  std::size_t next = 0;  // the first beat after the step's centre
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = (static_cast<double>(k) + 0.5) * step_seconds;
    while (next < beats.size() && beats[next] <= t) ++next;
    double start = 0.0, period = kDefaultBeatSeconds;
    if (beats.size() >= 2) {
      if (next == 0) {  // before the first beat: its interval, backwards
        period = beats[1] - beats[0];
        start = beats[0] - std::ceil((beats[0] - t) / period) * period;
      } else if (next == beats.size()) {  // after the last: its interval, on
        period = beats[next - 1] - beats[next - 2];
        start = beats[next - 1] + std::floor((t - beats[next - 1]) / period) * period;
      } else {
        start = beats[next - 1];
        period = beats[next] - beats[next - 1];
      }
    } else if (beats.size() == 1) {
      start = beats[0] + std::floor((t - beats[0]) / period) * period;
    } else {
      start = std::floor(t / period) * period;
    }
    clock.period[k] = period;
    clock.phase[k] = std::clamp((t - start) / period, 0.0, std::nextafter(1.0, 0.0));
  }
  return clock;
}

double accent(double phase, const MusicalParameters& p) {
  const double peak = p.accent_peak;
  // The mean of a(x) = (x / peak) e^(1 - x / peak) over [0, 1), in closed form.
  const double mean = std::exp(1.0) * peak * (1.0 - std::exp(-1.0 / peak) * (1.0 + 1.0 / peak));
  const double shape = (phase / peak) * std::exp(1.0 - phase / peak);
  return p.accent_floor + (1.0 - p.accent_floor) * shape / mean;
}

MusicalDrive musical_drive(const Rhythm& rhythm, const MusicalParameters& p) {
  check(p);
  if (!(std::isfinite(rhythm.step_seconds) && rhythm.step_seconds > 0.0))
    throw std::invalid_argument("musical motion: the rhythm's step must be positive");
  const std::size_t n = rhythm.steps();
  const std::vector<double> loudness = loudness_drive(rhythm.level_db, rhythm.step_seconds, p);
  const BeatClock clock = beat_clock(rhythm.beats, n, rhythm.step_seconds);

  MusicalDrive drive;
  drive.step_seconds = rhythm.step_seconds;
  drive.phase_rate.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Accent every beat, or every half (quarter...) of a slow one.
    double parts = 1.0;
    while (clock.period[k] / parts > p.accent_longest) parts *= 2.0;
    const double within = clock.phase[k] * parts;
    const double accent_phase = within - std::floor(within);
    const double period = std::clamp(clock.period[k], p.shortest_beat, p.longest_beat);
    drive.phase_rate[k] = p.phase_per_beat / period * loudness[k] * accent(accent_phase, p);
  }
  std::vector<double> clamped(loudness);
  for (double& value : clamped) value = std::clamp(value, 0.0, 1.0);
  const std::vector<double> reach =
      centred_mean(clamped, steps_in(p.reach_window, rhythm.step_seconds));
  drive.reach.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    drive.reach[k] = p.quiet_reach + (p.loud_reach - p.quiet_reach) * reach[k];
  return drive;
}

}  // namespace dancevo::motion
