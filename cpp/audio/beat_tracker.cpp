#include "audio/beat_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dancevo::audio {

namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("BeatTrackerParams::") + field + " " + rule);
}

// The mean of seg[i] * seg[i + lag] over the pairs that exist, 0 when none does.
double autocorrelation(std::span<const double> seg, std::size_t lag) {
  if (lag >= seg.size()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i + lag < seg.size(); ++i) sum += seg[i] * seg[i + lag];
  return sum / static_cast<double>(seg.size() - lag);
}

struct TempoCandidates {
  std::vector<std::size_t> lags;  // beat periods in frames, increasing
  std::vector<double> prior;      // log-normal weight of each
};

TempoCandidates candidates(double frame_seconds, const BeatTrackerParams& p) {
  TempoCandidates c;
  const auto shortest = static_cast<std::size_t>(60.0 / p.max_bpm / frame_seconds);
  const auto longest = static_cast<std::size_t>(60.0 / p.min_bpm / frame_seconds);
  for (std::size_t lag = std::max<std::size_t>(1, shortest); lag <= longest; ++lag) {
    const double bpm = 60.0 / (static_cast<double>(lag) * frame_seconds);
    const double octaves = std::log2(bpm / p.prior_bpm) / p.prior_octaves;
    c.lags.push_back(lag);
    c.prior.push_back(std::exp(-0.5 * octaves * octaves));
  }
  return c;
}

// Scores of every candidate period in one stretch, scaled so the best is 1.
std::vector<double> stretch_scores(std::span<const double> stretch, const TempoCandidates& c,
                                   const BeatTrackerParams& p) {
  double mean = 0.0;
  for (double v : stretch) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(1, stretch.size()));
  // Smoothed by a binomial kernel (1 4 6 4 1)/16 before correlating: a beat
  // period is rarely a whole number of frames, and a sharp click train would
  // otherwise correlate at neither neighbour of its true lag.
  std::vector<double> seg(stretch.size());
  constexpr double kernel[] = {1.0 / 16, 4.0 / 16, 6.0 / 16, 4.0 / 16, 1.0 / 16};
  for (std::size_t i = 0; i < stretch.size(); ++i) {
    double sum = 0.0;
    for (std::size_t k = 0; k < 5; ++k) {
      const std::size_t j = std::min(stretch.size() - 1, (i + k >= 2 ? i + k - 2 : 0));
      sum += kernel[k] * stretch[j];
    }
    seg[i] = sum - mean;
  }
  std::vector<double> scores(c.lags.size());
  double best = 0.0;
  for (std::size_t i = 0; i < c.lags.size(); ++i) {
    const std::size_t lag = c.lags[i];
    const double support = std::max(0.0, autocorrelation(seg, lag)) +
                           p.bar_support * std::max(0.0, autocorrelation(seg, 2 * lag)) +
                           p.phrase_support * std::max(0.0, autocorrelation(seg, 4 * lag));
    scores[i] = support * c.prior[i];
    best = std::max(best, scores[i]);
  }
  for (double& s : scores) s /= best + 1e-12;
  return scores;
}

// The most likely sequence of candidate indices, one per stretch (Viterbi).
std::vector<std::size_t> smooth_tempo_path(const std::vector<std::vector<double>>& scores,
                                           const TempoCandidates& c, double tempo_change) {
  const std::size_t n = c.lags.size();
  std::vector<double> log_lag(n);
  for (std::size_t i = 0; i < n; ++i) log_lag[i] = std::log(static_cast<double>(c.lags[i]));
  const auto observe = [](double s) { return std::log(s + 1e-3); };
  std::vector<double> score(n);
  for (std::size_t i = 0; i < n; ++i) score[i] = observe(scores[0][i]);
  std::vector<std::vector<std::size_t>> back(scores.size());
  std::vector<double> next(n);
  for (std::size_t w = 1; w < scores.size(); ++w) {
    back[w].resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      double best = -std::numeric_limits<double>::infinity();
      std::size_t from = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double jump = (log_lag[i] - log_lag[j]) / tempo_change;
        const double candidate = score[i] - 0.5 * jump * jump;
        if (candidate > best) best = candidate, from = i;
      }
      next[j] = best + observe(scores[w][j]);
      back[w][j] = from;
    }
    score.swap(next);
  }
  std::vector<std::size_t> path(scores.size());
  path.back() =
      static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
  for (std::size_t w = scores.size() - 1; w > 0; --w) path[w - 1] = back[w][path[w]];
  return path;
}

}  // namespace

void validate(const BeatTrackerParams& p) {
  require(std::isfinite(p.min_bpm) && p.min_bpm >= 20.0, "min_bpm", "must be at least 20");
  require(std::isfinite(p.max_bpm) && p.max_bpm > p.min_bpm && p.max_bpm <= 600.0, "max_bpm",
          "must be above min_bpm and at most 600");
  require(std::isfinite(p.prior_bpm) && p.prior_bpm > 0.0, "prior_bpm", "must be positive");
  require(std::isfinite(p.prior_octaves) && p.prior_octaves > 0.0, "prior_octaves",
          "must be positive");
  require(std::isfinite(p.window_seconds) && p.window_seconds >= 2.0, "window_seconds",
          "must be at least 2");
  require(std::isfinite(p.hop_seconds) && p.hop_seconds > 0.0, "hop_seconds", "must be positive");
  require(std::isfinite(p.bar_support) && p.bar_support >= 0.0, "bar_support", "must be >= 0");
  require(std::isfinite(p.phrase_support) && p.phrase_support >= 0.0, "phrase_support",
          "must be >= 0");
  require(std::isfinite(p.tempo_change) && p.tempo_change > 0.0, "tempo_change",
          "must be positive");
  require(std::isfinite(p.tightness) && p.tightness >= 0.0, "tightness", "must be >= 0");
}

std::vector<double> normalised_onsets(std::span<const float> onset, double frame_seconds) {
  const std::size_t n = onset.size();
  // A centred running mean over about one second (fewer frames at the ends).
  const auto half = static_cast<std::size_t>(std::lround(0.5 / frame_seconds));
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + onset[i];
  std::vector<double> result(n);
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i > half ? i - half : 0;
    const std::size_t hi = std::min(n, i + half + 1);
    const double mean = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    result[i] = std::max(0.0, static_cast<double>(onset[i]) - mean);
    sum += result[i];
    sum_squares += result[i] * result[i];
  }
  if (n == 0) return result;
  const double mean = sum / static_cast<double>(n);
  const double spread =
      std::sqrt(std::max(0.0, sum_squares / static_cast<double>(n) - mean * mean));
  if (spread > 0.0)
    for (double& v : result) v /= spread;
  return result;
}

std::vector<double> local_beat_periods(std::span<const double> onsets, double frame_seconds,
                                       const BeatTrackerParams& p) {
  validate(p);
  const std::size_t n = onsets.size();
  if (n == 0) return {};
  const TempoCandidates c = candidates(frame_seconds, p);
  const auto window =
      std::max<std::size_t>(1, static_cast<std::size_t>(p.window_seconds / frame_seconds));
  const auto hop =
      std::max<std::size_t>(1, static_cast<std::size_t>(p.hop_seconds / frame_seconds));
  std::vector<std::size_t> starts{0};
  while (starts.back() + hop + window <= n) starts.push_back(starts.back() + hop);
  std::vector<std::vector<double>> scores;
  for (const std::size_t start : starts) {
    const std::size_t length = std::min(window, n - start);
    scores.push_back(stretch_scores(onsets.subspan(start, length), c, p));
  }
  const std::vector<std::size_t> path = smooth_tempo_path(scores, c, p.tempo_change);
  // Each estimate belongs to its stretch's centre; frames between centres get
  // the period linearly between them, frames outside the nearest one's.
  std::vector<double> periods(n);
  const double half_window = static_cast<double>(std::min(window, n)) / 2.0;
  for (std::size_t f = 0; f < n; ++f) {
    const double position = (static_cast<double>(f) - half_window) / static_cast<double>(hop);
    if (position <= 0.0 || starts.size() == 1) {
      periods[f] = static_cast<double>(c.lags[path.front()]);
    } else if (position >= static_cast<double>(starts.size() - 1)) {
      periods[f] = static_cast<double>(c.lags[path.back()]);
    } else {
      const auto w = static_cast<std::size_t>(position);
      const double t = position - static_cast<double>(w);
      periods[f] = (1.0 - t) * static_cast<double>(c.lags[path[w]]) +
                   t * static_cast<double>(c.lags[path[w + 1]]);
    }
  }
  return periods;
}

std::vector<double> track_beats(std::span<const float> onset, double frame_seconds,
                                const BeatTrackerParams& p) {
  validate(p);
  if (!(std::isfinite(frame_seconds) && frame_seconds > 0.0))
    throw std::invalid_argument("track_beats: frame_seconds must be positive");
  const std::vector<double> o = normalised_onsets(onset, frame_seconds);
  const std::size_t n = o.size();
  if (static_cast<double>(n) * frame_seconds < 60.0 / p.min_bpm) return {};
  const std::vector<double> period = local_beat_periods(o, frame_seconds, p);

  // score[t]: the best total of a beat sequence ending with a beat at t.
  std::vector<double> score(o);
  std::vector<std::ptrdiff_t> previous(n, -1);
  for (std::size_t t = 0; t < n; ++t) {
    const double P = period[t];
    const double latest = static_cast<double>(t) - P / 2.0;
    if (latest <= 0.0) continue;
    const auto hi = static_cast<std::size_t>(latest);  // exclusive
    const double earliest = static_cast<double>(t) - 2.0 * P;
    const std::size_t lo = earliest > 0.0 ? static_cast<std::size_t>(earliest) : 0;
    double best = -std::numeric_limits<double>::infinity();
    std::size_t from = lo;
    for (std::size_t tau = lo; tau < hi; ++tau) {
      const double off = std::log(static_cast<double>(t - tau) / P);
      const double candidate = score[tau] - p.tightness * off * off;
      if (candidate > best) best = candidate, from = tau;
    }
    if (hi > lo) {
      score[t] = o[t] + best;
      previous[t] = static_cast<std::ptrdiff_t>(from);
    }
  }
  // The sequence ends at the best score within the last beat period.
  const auto tail = static_cast<std::size_t>(std::max(1.0, period.back()));
  std::size_t end = n - std::min(n, tail);
  for (std::size_t t = end; t < n; ++t)
    if (score[t] > score[end]) end = t;
  std::vector<double> beats;
  for (std::ptrdiff_t t = static_cast<std::ptrdiff_t>(end); t >= 0;
       t = previous[static_cast<std::size_t>(t)])
    beats.push_back(static_cast<double>(t + 1) * frame_seconds);
  std::reverse(beats.begin(), beats.end());
  return beats;
}

}  // namespace dancevo::audio
