#pragma once
// The paper's hearing as a streaming object: feed mono samples at 44.1 kHz in
// blocks of any size; every full window of kWindowSize samples (windows follow
// one another without overlap) adds one row of 16 pulses, DC first, then the 15
// bands from low to high. A trailing partial window is not analysed.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "audio/band_layout.hpp"
#include "audio/hearing_params.hpp"
#include "common/input_matrix.hpp"

namespace dancevo::audio {

inline constexpr std::size_t kAudioInputs = kBandCount + 1;

// The intermediate values of the paper's Figure 2, one row per step and one
// column per input, kept only when asked for.
struct PulseTraces {
  std::vector<float> energy;   // E_t: the band's energy (sum of |X_k|^2)
  std::vector<float> ratio;    // x_t: its novelty, the sigmoid's argument
  std::vector<float> sigmoid;  // f(x_t), before the decay
};

class PulseAnalyzer {
 public:
  // Throws std::invalid_argument on parameters out of range.
  explicit PulseAnalyzer(const HearingParams& params, bool keep_traces = false);
  ~PulseAnalyzer();
  PulseAnalyzer(PulseAnalyzer&&) noexcept;
  PulseAnalyzer& operator=(PulseAnalyzer&&) noexcept;

  void push(std::span<const float> samples);

  // The pulses so far: steps x 16, step_seconds = kStepSeconds.
  const InputMatrix& pulses() const noexcept { return pulses_; }
  InputMatrix take_pulses() { return std::move(pulses_); }
  const PulseTraces& traces() const noexcept { return traces_; }
  const Bands& bands() const noexcept;

  // Column names: "dc", then "band01" .. "band15".
  static std::vector<std::string> input_names();

 private:
  struct Engine;
  std::unique_ptr<Engine> engine_;
  InputMatrix pulses_;
  PulseTraces traces_;
  bool keep_traces_;
};

}  // namespace dancevo::audio
