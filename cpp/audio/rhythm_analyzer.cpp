#include "audio/rhythm_analyzer.hpp"

#include <kiss_fftr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dancevo::audio {

namespace {

constexpr std::size_t kHop = kWindowSize / 2;
constexpr std::size_t kOnsetBands = 24;
constexpr double kLowestHz = 40.0, kHighestHz = 16000.0;
constexpr double kLowHz = 250.0;  // below this a band counts twice
constexpr double kLowWeight = 2.0;
// Band energies below this (an unnormalised FFT's |X|^2 summed over the band;
// a full-scale sine gives about 6.5e4) count as this: about 78 dB below full
// scale, so that noise far under the music does not make onsets.
constexpr double kBandFloor = 1e-3;

struct Plan {
  kiss_fftr_cfg cfg = nullptr;
  Plan() : cfg(kiss_fftr_alloc(static_cast<int>(kWindowSize), 0, nullptr, nullptr)) {
    if (cfg == nullptr) throw std::runtime_error("KissFFT could not allocate its plan");
  }
  ~Plan() { kiss_fftr_free(cfg); }
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;
};

// Bin edges of the onset bands: log-spaced, every band at least one bin wide.
std::array<std::size_t, kOnsetBands + 1> onset_band_edges() {
  std::array<std::size_t, kOnsetBands + 1> edges{};
  for (std::size_t i = 0; i <= kOnsetBands; ++i) {
    const double hz =
        kLowestHz * std::pow(kHighestHz / kLowestHz, static_cast<double>(i) / kOnsetBands);
    auto bin = static_cast<std::size_t>(std::lround(hz * kWindowSize / kReferenceSampleRate));
    bin = std::max<std::size_t>(bin, 1);
    if (i > 0) bin = std::max(bin, edges[i - 1] + 1);
    edges[i] = bin;
  }
  return edges;
}

}  // namespace

struct RhythmAnalyzer::Engine {
  Plan plan;
  std::array<std::size_t, kOnsetBands + 1> edges = onset_band_edges();
  std::array<double, kOnsetBands> weights{};
  double weight_sum = 0.0;
  std::vector<float> hann = std::vector<float>(kWindowSize);
  std::vector<float> frame = std::vector<float>(kWindowSize);
  std::vector<kiss_fft_cpx> spectrum = std::vector<kiss_fft_cpx>(kWindowSize / 2 + 1);
  std::array<double, kOnsetBands> previous_db{};
  bool first_frame = true;
  // Samples not yet consumed by an onset frame; the first one is at sample
  // `buffer_start` of the song (always a multiple of kHop).
  std::vector<float> buffer;
  std::size_t buffer_start = 0;
  // The current step window's running sum of squares.
  double step_squares = 0.0;
  std::size_t step_filled = 0;
  std::vector<float> onset;
  std::vector<float> levels;

  Engine() {
    for (std::size_t i = 0; i < kWindowSize; ++i)  // periodic Hann
      hann[i] = static_cast<float>(
          0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / kWindowSize));
    for (std::size_t b = 0; b < kOnsetBands; ++b) {
      const double hz = static_cast<double>(edges[b]) * kReferenceSampleRate / kWindowSize;
      weights[b] = hz < kLowHz ? kLowWeight : 1.0;
      weight_sum += weights[b];
    }
  }

  void level(std::span<const float> samples) {
    for (const float s : samples) {
      step_squares += static_cast<double>(s) * s;
      if (++step_filled == kWindowSize) {
        const double mean = step_squares / kWindowSize;
        levels.push_back(static_cast<float>(
            std::max<double>(kSilentLevelDb, 10.0 * std::log10(std::max(mean, 1e-300)))));
        step_squares = 0.0;
        step_filled = 0;
      }
    }
  }

  void onset_frame(const float* samples) {
    for (std::size_t i = 0; i < kWindowSize; ++i) frame[i] = samples[i] * hann[i];
    kiss_fftr(plan.cfg, frame.data(), spectrum.data());
    double rise = 0.0;
    for (std::size_t b = 0; b < kOnsetBands; ++b) {
      double energy = 0.0;
      for (std::size_t k = edges[b]; k < edges[b + 1] && k <= kWindowSize / 2; ++k)
        energy += static_cast<double>(spectrum[k].r) * spectrum[k].r +
                  static_cast<double>(spectrum[k].i) * spectrum[k].i;
      const double db = 10.0 * std::log10(std::max(energy, kBandFloor));
      if (!first_frame) rise += weights[b] * std::max(0.0, db - previous_db[b]);
      previous_db[b] = db;
    }
    first_frame = false;
    onset.push_back(static_cast<float>(rise / weight_sum));
  }

  void push(std::span<const float> samples) {
    level(samples);
    buffer.insert(buffer.end(), samples.begin(), samples.end());
    std::size_t used = 0;
    while (buffer.size() - used >= kWindowSize) {
      onset_frame(buffer.data() + used);
      used += kHop;
    }
    buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used));
    buffer_start += used;
  }
};

RhythmAnalyzer::RhythmAnalyzer() : engine_(std::make_unique<Engine>()) {}
RhythmAnalyzer::~RhythmAnalyzer() = default;
RhythmAnalyzer::RhythmAnalyzer(RhythmAnalyzer&&) noexcept = default;
RhythmAnalyzer& RhythmAnalyzer::operator=(RhythmAnalyzer&&) noexcept = default;

void RhythmAnalyzer::push(std::span<const float> samples) { engine_->push(samples); }

std::span<const float> RhythmAnalyzer::onset_strength() const noexcept { return engine_->onset; }
std::span<const float> RhythmAnalyzer::levels() const noexcept { return engine_->levels; }

Rhythm RhythmAnalyzer::finish(const BeatTrackerParams& params) const {
  Rhythm rhythm;
  rhythm.step_seconds = kStepSeconds;
  rhythm.level_db = engine_->levels;
  rhythm.beats = track_beats(engine_->onset, kOnsetFrameSeconds, params);
  rhythm.beat_source = rhythm.beats.empty() ? BeatSource::none : BeatSource::tracked;
  return rhythm;
}

}  // namespace dancevo::audio
