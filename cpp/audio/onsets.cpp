#include "audio/onsets.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/errors.hpp"

namespace dancevo::audio {

std::vector<double> pick_onsets(const InputMatrix& pulses, const OnsetPicking& picking) {
  const std::size_t steps = pulses.steps();
  const std::size_t channels = pulses.channels();
  std::vector<double> rise(steps, 0.0);
  for (std::size_t t = 1; t < steps; ++t) {
    const auto now = pulses.row(t);
    const auto before = pulses.row(t - 1);
    double sum = 0;
    double weights = 0;
    for (std::size_t c = 0; c < channels; ++c) {
      const auto weight = static_cast<double>(c * c);
      sum += weight * std::max(0.0f, now[c] - before[c]);
      weights += weight;
    }
    rise[t] = weights == 0 ? 0.0 : sum / weights;
  }
  const auto gap =
      static_cast<std::size_t>(std::ceil(picking.min_gap_seconds / pulses.step_seconds));
  std::vector<double> onsets;
  for (std::size_t t = 1; t < steps; ++t) {
    if (rise[t] < picking.threshold) continue;
    const std::size_t from = t > gap ? t - gap : 0;
    const std::size_t to = std::min(steps, t + gap + 1);
    bool is_peak = true;
    for (std::size_t u = from; u < to && is_peak; ++u)
      // Ties go to the earliest step, so a flat top gives one onset.
      is_peak = u < t ? rise[u] < rise[t] : rise[u] <= rise[t];
    if (is_peak) onsets.push_back(static_cast<double>(t) * pulses.step_seconds);
  }
  return onsets;
}

OnsetScore score_onsets(const std::vector<double>& detected, const std::vector<double>& truth,
                        double tolerance) {
  OnsetScore score;
  score.detected = detected.size();
  score.truth = truth.size();
  std::size_t d = 0;
  std::size_t t = 0;
  while (d < detected.size() && t < truth.size()) {
    if (std::abs(detected[d] - truth[t]) <= tolerance) {
      ++score.matched;
      ++d;
      ++t;
    } else if (detected[d] < truth[t]) {
      ++d;
    } else {
      ++t;
    }
  }
  const auto ratio = [](std::size_t a, std::size_t b) {
    return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
  };
  score.precision = ratio(score.matched, score.detected);
  score.recall = ratio(score.matched, score.truth);
  const double sum = score.precision + score.recall;
  score.f_measure = sum == 0 ? 0.0 : 2 * score.precision * score.recall / sum;
  return score;
}

std::vector<double> read_truth_times(const std::filesystem::path& csv, const std::string& kind,
                                     double merge_seconds) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv, "cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line.rfind("time_s,", 0) != 0)
    throw InputError(csv, "not a truth CSV (the first line must start with time_s,)");
  std::vector<double> times;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::string time, tick, row_kind;
    if (!std::getline(fields, time, ',') || !std::getline(fields, tick, ',') ||
        !std::getline(fields, row_kind, ','))
      throw InputError(csv, "line " + std::to_string(number) + " has fewer than 3 fields");
    if (row_kind != kind) continue;
    try {
      times.push_back(std::stod(time));
    } catch (const std::exception&) {
      throw InputError(csv, "line " + std::to_string(number) + ": '" + time + "' is not a time");
    }
  }
  // A truth without the rows asked for would score or fold over nothing and
  // print figures of nothing: name the file instead.
  if (times.empty()) throw InputError(csv, "has no \"" + kind + "\" rows");
  std::sort(times.begin(), times.end());
  std::vector<double> merged;
  for (double time : times)
    if (merged.empty() || time - merged.back() > merge_seconds) merged.push_back(time);
  return merged;
}

std::vector<double> parse_onset_lines(const std::string& text) {
  std::vector<double> times;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    try {
      std::size_t used = 0;
      const double value = std::stod(line, &used);
      if (used > 0 && std::isfinite(value)) times.push_back(value);
    } catch (const std::exception&) {
      // not a number: aubio's banner or a blank line
    }
  }
  std::sort(times.begin(), times.end());
  return times;
}

}  // namespace dancevo::audio
