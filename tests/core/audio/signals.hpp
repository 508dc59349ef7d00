#pragma once
// Synthetic test signals, made here so every expected answer is known exactly.
#include <cmath>
#include <cstddef>
#include <vector>

#include "common/input_matrix.hpp"

namespace dancevo::test {

inline const double kPi = std::acos(-1.0);

// A sine whose period divides the window: bin `bin` exactly, no leakage.
inline std::vector<float> bin_tone(std::size_t bin, std::size_t samples, double amplitude = 0.5) {
  std::vector<float> x(samples);
  for (std::size_t n = 0; n < samples; ++n)
    x[n] = static_cast<float>(amplitude * std::sin(2 * kPi * static_cast<double>(bin * n) /
                                                   static_cast<double>(kWindowSize)));
  return x;
}

// Short decaying clicks at `bpm`, the first at `first_seconds`, over a noise
// bed at -100 dBFS (below every floor), so that no band is exactly zero.
inline std::vector<float> click_train(double bpm, double seconds,
                                      double rate = kReferenceSampleRate,
                                      double first_seconds = 0.5) {
  std::vector<float> x(static_cast<std::size_t>(seconds * rate));
  unsigned state = 12345;
  for (auto& v : x) {  // a tiny LCG noise bed, so no band is exactly silent
    state = state * 1103515245u + 12345u;
    v = static_cast<float>(1e-5 * ((state >> 8) / 8388608.0 - 1.0));
  }
  for (double t = first_seconds; t < seconds; t += 60.0 / bpm) {
    const auto start = static_cast<std::size_t>(t * rate);
    for (std::size_t n = 0; n < static_cast<std::size_t>(0.01 * rate) && start + n < x.size(); ++n)
      x[start + n] +=
          static_cast<float>(0.8 * std::exp(-static_cast<double>(n) / (0.002 * rate)) *
                             std::sin(2 * kPi * 3000.0 * static_cast<double>(n) / rate));
  }
  return x;
}

}  // namespace dancevo::test
