#pragma once
// What a dancer's network hears over a whole song: one row per step, one
// column per input, every value in [0, 1]. Audio gives 16 columns, MIDI 4.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace dancevo {

// The paper's step: one window of 1024 samples at 44.1 kHz, about 1/43 s.
// Audio is resampled to 44.1 kHz and MIDI is sampled on the same grid, so every
// song steps at this rate.
inline constexpr double kReferenceSampleRate = 44100.0;
inline constexpr std::size_t kWindowSize = 1024;
inline constexpr double kStepSeconds = static_cast<double>(kWindowSize) / kReferenceSampleRate;

enum class InputKind { audio, midi };

struct InputMatrix {
  InputKind kind = InputKind::audio;
  double step_seconds = kStepSeconds;
  std::vector<std::string> names;  // one per column
  std::vector<float> values;       // steps x names.size(), row-major

  std::size_t channels() const noexcept { return names.size(); }
  std::size_t steps() const noexcept { return channels() == 0 ? 0 : values.size() / channels(); }
  std::span<const float> row(std::size_t step) const {
    return {values.data() + step * channels(), channels()};
  }
  double seconds() const noexcept { return static_cast<double>(steps()) * step_seconds; }
};

}  // namespace dancevo
