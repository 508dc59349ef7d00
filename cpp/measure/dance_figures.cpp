#include "measure/dance_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancevo::measure {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool inside(double t, std::span<const Stretch> stretches) {
  for (const Stretch& s : stretches)
    if (t >= s.from && t < s.to) return true;
  return false;
}

bool overlaps(double from, double to, std::span<const Stretch> stretches) {
  for (const Stretch& s : stretches)
    if (from < s.to && to > s.from) return true;
  return false;
}

double pearson(std::span<const double> x, std::span<const double> y) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 3) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0 && syy > 0)) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

double loudness_r(std::span<const double> speed, double fps, const Rhythm& rhythm,
                  std::span<const Stretch> silent) {
  std::vector<double> window_speed, window_db;
  const double song_seconds = static_cast<double>(rhythm.steps()) * rhythm.step_seconds;
  for (double from = 0.0; from + kLoudnessWindowSeconds <= song_seconds + 1e-9;
       from += kLoudnessWindowSeconds) {
    const double to = from + kLoudnessWindowSeconds;
    if (overlaps(from, to, silent)) continue;
    double speeds = 0.0, power = 0.0;
    std::size_t frames = 0, steps = 0;
    for (auto f = static_cast<std::size_t>(std::ceil(from * fps));
         f < speed.size() && static_cast<double>(f) / fps < to; ++f)
      speeds += speed[f], ++frames;
    for (auto k = static_cast<std::size_t>(std::max(0.0, from / rhythm.step_seconds - 0.5));
         k < rhythm.steps(); ++k) {
      const double centre = (static_cast<double>(k) + 0.5) * rhythm.step_seconds;
      if (centre >= to) break;
      if (centre < from) continue;
      power += std::pow(10.0, rhythm.level_db[k] / 10.0), ++steps;
    }
    if (frames == 0 || steps == 0) continue;
    window_speed.push_back(speeds / static_cast<double>(frames));
    window_db.push_back(10.0 * std::log10(std::max(power / static_cast<double>(steps), 1e-30)));
  }
  return pearson(window_speed, window_db);
}

}  // namespace

std::vector<double> joint_speed(const motion::Performance& p) {
  std::vector<double> speed(p.frames, 0.0);
  for (std::size_t f = 1; f < p.frames; ++f) {
    double sum = 0.0;
    for (std::size_t c = 0; c < p.channels; ++c)
      sum += std::abs(p.degrees[f * p.channels + c] - p.degrees[(f - 1) * p.channels + c]);
    speed[f] = p.channels == 0 ? 0.0 : sum / static_cast<double>(p.channels) * p.fps;
  }
  if (p.frames > 1) speed[0] = speed[1];
  return speed;
}

std::vector<Stretch> silent_stretches(const Rhythm& rhythm, double below_db,
                                      double shortest_seconds) {
  std::vector<Stretch> stretches;
  std::size_t k = 0;
  while (k < rhythm.steps()) {
    if (!(rhythm.level_db[k] < below_db)) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < rhythm.steps() && rhythm.level_db[end] < below_db) ++end;
    const Stretch s{static_cast<double>(k) * rhythm.step_seconds,
                    static_cast<double>(end) * rhythm.step_seconds};
    if (s.to - s.from >= shortest_seconds) stretches.push_back(s);
    k = end;
  }
  return stretches;
}

BeatFold fold_over_beats(std::span<const double> speed, double fps, std::span<const double> beats,
                         std::span<const Stretch> silent) {
  BeatFold fold;
  if (beats.size() < 2) {
    fold.modulation = kNaN;
    return fold;
  }
  std::array<double, kBeatBins> sum{};
  std::array<std::size_t, kBeatBins> count{};
  std::size_t beat = 0;
  for (std::size_t f = 0; f < speed.size(); ++f) {
    const double t = static_cast<double>(f) / fps;
    if (t < beats.front()) continue;
    while (beat + 1 < beats.size() && beats[beat + 1] <= t) ++beat;
    if (beat + 1 >= beats.size()) break;
    if (inside(t, silent)) continue;
    const double phase = (t - beats[beat]) / (beats[beat + 1] - beats[beat]);
    const auto bin = std::min(kBeatBins - 1, static_cast<std::size_t>(phase * kBeatBins));
    sum[bin] += speed[f];
    ++count[bin];
  }
  double mean = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t b = 0; b < kBeatBins; ++b) {
    if (count[b] == 0) {
      fold.modulation = kNaN;
      return fold;
    }
    fold.profile[b] = sum[b] / static_cast<double>(count[b]);
    mean += fold.profile[b] / kBeatBins;
    low = std::min(low, fold.profile[b]);
    high = std::max(high, fold.profile[b]);
  }
  fold.modulation = mean > 0.0 ? (high - low) / mean : kNaN;
  for (double& value : fold.profile) value = mean > 0.0 ? value / mean : 0.0;
  return fold;
}

DanceFigures dance_figures(const motion::Performance& performance, const Rhythm& rhythm,
                           std::span<const double> beats) {
  const std::vector<double> speed = joint_speed(performance);
  const std::vector<Stretch> silent = silent_stretches(rhythm);
  DanceFigures figures;
  double in = 0.0, out = 0.0;
  std::size_t n_in = 0, n_out = 0;
  for (std::size_t f = 0; f < speed.size(); ++f) {
    if (inside(static_cast<double>(f) / performance.fps, silent))
      in += speed[f], ++n_in;
    else
      out += speed[f], ++n_out;
  }
  figures.mean_speed = n_out > 0 ? out / static_cast<double>(n_out) : kNaN;
  figures.silence_ratio = n_in > 0 && figures.mean_speed > 0.0
                              ? in / static_cast<double>(n_in) / figures.mean_speed
                              : kNaN;
  figures.loudness_r = loudness_r(speed, performance.fps, rhythm, silent);
  figures.beat = fold_over_beats(speed, performance.fps, beats, silent);
  std::vector<double> slow(beats.begin(), beats.end());
  for (double& b : slow) b = beats.front() + kControlStretch * (b - beats.front());
  figures.beat_control = fold_over_beats(speed, performance.fps, slow, silent).modulation;
  return figures;
}

double variety(std::span<const motion::Performance> performances) {
  std::vector<double> pairs;
  for (std::size_t i = 0; i < performances.size(); ++i) {
    for (std::size_t j = i + 1; j < performances.size(); ++j) {
      const auto& a = performances[i].degrees;
      const auto& b = performances[j].degrees;
      if (a.size() != b.size())
        throw std::invalid_argument("variety: the performances have different shapes");
      double sum = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k) sum += std::abs(a[k] - b[k]);
      pairs.push_back(a.empty() ? 0.0 : sum / static_cast<double>(a.size()));
    }
  }
  if (pairs.empty()) return kNaN;
  std::sort(pairs.begin(), pairs.end());
  const std::size_t n = pairs.size();
  return n % 2 == 1 ? pairs[n / 2] : 0.5 * (pairs[n / 2 - 1] + pairs[n / 2]);
}

}  // namespace dancevo::measure
