#include "audio/pulse_analyzer.hpp"

#include <kiss_fftr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dancevo::audio {

namespace {

// The energy of white noise at -100 dBFS in one bin of an unnormalised
// N-point FFT (N sigma^2): below it a band counts as silent. Adding it to both
// sides of the ratio keeps silence, a DC offset and a first click finite.
constexpr double kSilenceSigma = 1e-5;

struct FftConfig {
  kiss_fftr_cfg cfg = nullptr;
  explicit FftConfig(std::size_t n)
      : cfg(kiss_fftr_alloc(static_cast<int>(n), 0, nullptr, nullptr)) {
    if (cfg == nullptr) throw std::runtime_error("KissFFT could not allocate its plan");
  }
  ~FftConfig() { kiss_fftr_free(cfg); }
  FftConfig(const FftConfig&) = delete;
  FftConfig& operator=(const FftConfig&) = delete;
};

// A running mean over the last `size` values, exact over a whole song because
// it keeps the sum in double and re-adds it from the ring now and then.
class RunningMean {
 public:
  explicit RunningMean(std::size_t size) : ring_(size, 0.0) {}
  // The mean of the values pushed so far, at most `size` of them; 0 when none.
  double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }
  std::size_t count() const { return count_; }
  void push(double value) {
    if (count_ == ring_.size())
      sum_ -= ring_[next_];
    else
      ++count_;
    ring_[next_] = value;
    sum_ += value;
    next_ = (next_ + 1) % ring_.size();
    if (next_ == 0) resum();
  }

 private:
  void resum() {
    sum_ = 0;
    for (std::size_t i = 0; i < count_; ++i) sum_ += ring_[i];
  }
  std::vector<double> ring_;
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  double sum_ = 0;
};

// The largest of the last `size` values. The history is short (43), so a scan
// of the ring is cheaper than keeping a monotonic queue.
class RunningMax {
 public:
  explicit RunningMax(std::size_t size) : ring_(size, 0.0) {}
  double max() const { return *std::max_element(ring_.begin(), ring_.end()); }
  void push(double value) {
    ring_[next_] = value;
    next_ = (next_ + 1) % ring_.size();
  }

 private:
  std::vector<double> ring_;
  std::size_t next_ = 0;
};

}  // namespace

struct PulseAnalyzer::Engine {
  HearingParams params;
  Bands bands;
  FftConfig fft{kWindowSize};
  std::vector<float> window = std::vector<float>(kWindowSize);
  std::vector<float> taper;  // empty for the rectangular window
  std::vector<float> tapered = std::vector<float>(kWindowSize);
  std::size_t filled = 0;
  std::vector<kiss_fft_cpx> spectrum = std::vector<kiss_fft_cpx>(kWindowSize / 2 + 1);
  std::vector<float> power = std::vector<float>(kWindowSize / 2 + 1);
  std::array<double, kAudioInputs> floor{};
  std::vector<RunningMean> history;
  std::array<double, kAudioInputs> previous{};  // I_(t-1)
  double f_at_zero = 0;
  std::array<double, kAudioInputs> bins_per_input{};
  RunningMax loudness{1};   // the loudest window's power per bin over the history
  double quiet_factor = 0;  // 10^(-quiet_below_db / 10), 0 when off

  explicit Engine(const HearingParams& p)
      : params(p), bands(make_bands(p.bands, kWindowSize, kReferenceSampleRate)) {
    const double bin_floor = static_cast<double>(kWindowSize) * kSilenceSigma * kSilenceSigma;
    bins_per_input[0] = 1;
    for (std::size_t b = 0; b < kBandCount; ++b) {
      double weight = 0;
      for (float w : bands.bands[b].weights) weight += w;
      bins_per_input[b + 1] = weight;
    }
    for (std::size_t c = 0; c < kAudioInputs; ++c) floor[c] = bin_floor * bins_per_input[c];
    loudness = RunningMax(p.history);
    if (p.quiet_below_db > 0) quiet_factor = std::pow(10.0, -p.quiet_below_db / 10.0);
    history.assign(kAudioInputs, RunningMean(p.history));
    f_at_zero = 1.0 / (1.0 + std::exp(p.alpha * p.beta));
    if (p.window == Window::hann) {
      // The periodic Hann window: a tone of whole cycles per window spreads
      // over exactly three bins, so it stays inside its band.
      taper.resize(kWindowSize);
      const double pi = std::acos(-1.0);
      for (std::size_t n = 0; n < kWindowSize; ++n)
        taper[n] =
            static_cast<float>(0.5 - 0.5 * std::cos(2 * pi * static_cast<double>(n) / kWindowSize));
    }
  }

  std::array<double, kAudioInputs> energies() {
    const float* block = window.data();
    if (!taper.empty()) {
      for (std::size_t n = 0; n < kWindowSize; ++n) tapered[n] = window[n] * taper[n];
      block = tapered.data();
    }
    kiss_fftr(fft.cfg, block, spectrum.data());
    for (std::size_t k = 0; k < power.size(); ++k)
      power[k] = spectrum[k].r * spectrum[k].r + spectrum[k].i * spectrum[k].i;
    double total = 0;
    for (float p : power) total += p;
    loudness.push(total / static_cast<double>(power.size()));
    std::array<double, kAudioInputs> energy{};
    energy[0] = power[0];
    for (std::size_t b = 0; b < kBandCount; ++b) {
      const Band& band = bands.bands[b];
      double sum = 0;
      for (std::size_t j = 0; j < band.bins.size(); ++j)
        sum += band.weights[j] * power[band.bins[j]];
      energy[b + 1] = sum;
    }
    return energy;
  }

  // x_t for one input; updates that input's history afterwards.
  double novelty(std::size_t input, double energy) {
    RunningMean& recent = history[input];
    double x = 0;
    if (params.novelty == Novelty::energy_ratio) {
      // No history yet (the first window): nothing can be a surprise.
      x = recent.count() == 0 ? 1.0 : (energy + floor[input]) / (recent.mean() + floor[input]);
      recent.push(energy);
    } else {
      // Below the quiet level a band counts as silent, now and in its past.
      const double level = 10.0 * std::log10(energy + floor[input]);
      const double quiet =
          10.0 *
          std::log10(std::max(floor[input], quiet_factor * loudness.max() * bins_per_input[input]));
      x = recent.count() == 0
              ? 0.0
              : std::max(0.0, std::max(level, quiet) - std::max(recent.mean(), quiet));
      recent.push(level);
    }
    return x;
  }
};

PulseAnalyzer::PulseAnalyzer(const HearingParams& params, bool keep_traces)
    : keep_traces_(keep_traces) {
  validate(params);
  engine_ = std::make_unique<Engine>(params);
  pulses_.kind = InputKind::audio;
  pulses_.step_seconds = kStepSeconds;
  pulses_.names = input_names();
}

PulseAnalyzer::~PulseAnalyzer() = default;
PulseAnalyzer::PulseAnalyzer(PulseAnalyzer&&) noexcept = default;
PulseAnalyzer& PulseAnalyzer::operator=(PulseAnalyzer&&) noexcept = default;

const Bands& PulseAnalyzer::bands() const noexcept { return engine_->bands; }

std::vector<std::string> PulseAnalyzer::input_names() {
  std::vector<std::string> names{"dc"};
  for (std::size_t b = 1; b <= kBandCount; ++b) {
    char name[16];
    std::snprintf(name, sizeof(name), "band%02zu", b);
    names.emplace_back(name);
  }
  return names;
}

void PulseAnalyzer::push(std::span<const float> samples) {
  Engine& e = *engine_;
  const HearingParams& p = e.params;
  while (!samples.empty()) {
    const std::size_t take = std::min(samples.size(), kWindowSize - e.filled);
    std::copy_n(samples.begin(), take, e.window.begin() + static_cast<std::ptrdiff_t>(e.filled));
    e.filled += take;
    samples = samples.subspan(take);
    if (e.filled < kWindowSize) break;
    e.filled = 0;

    const auto energy = e.energies();
    for (std::size_t input = 0; input < kAudioInputs; ++input) {
      const double x = e.novelty(input, energy[input]);
      double f = 1.0 / (1.0 + std::exp(-p.alpha * (x - p.beta)));
      // Log flux is 0 whenever nothing rises: rescale f so that this rest is
      // silence (0) rather than f(0), and the inputs still span [0, 1].
      if (p.novelty == Novelty::log_flux) f = (f - e.f_at_zero) / (1.0 - e.f_at_zero);
      // The paper's decay; the sum saturates at 1 so that inputs stay in [0, 1].
      const double pulse = std::min(1.0, f + p.gamma * e.previous[input]);
      e.previous[input] = pulse;
      pulses_.values.push_back(static_cast<float>(pulse));
      if (keep_traces_) {
        traces_.energy.push_back(static_cast<float>(energy[input]));
        traces_.ratio.push_back(static_cast<float>(x));
        traces_.sigmoid.push_back(static_cast<float>(f));
      }
    }
  }
}

}  // namespace dancevo::audio
