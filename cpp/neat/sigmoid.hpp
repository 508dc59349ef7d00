#pragma once
// NEAT's steepened sigmoid 1 / (1 + exp(-4.9 x)), outputs in [0, 1].
//
// The network evaluates it with its own exp, built from float +, -, * and a
// power-of-two scale only, for two reasons: the loop over a step's nodes
// vectorises (a call to std::exp would not), and the result is bit-identical on
// every IEEE-754 machine (libm's expf is not). Its error against the exact
// sigmoid is checked by the tests (below 2e-7 absolute over [-30, 30]; see
// NEAT.md).
#include <bit>
#include <cmath>
#include <cstdint>

namespace dancevo::neat {

inline constexpr float kSigmoidSlope = 4.9f;
// Beyond +-17 the sigmoid is 1 or within 7e-37 of 0 in float, and
// 4.9 * 17 = 83.3 keeps exp's argument inside the normal float range.
inline constexpr float kSigmoidInputLimit = 17.0f;

// A sum that is not a number counts as 0, the sigmoid's middle: a file may hold
// any finite weights, and two of +-3e38 into one node meet as inf - inf. So
// every output stays in [0, 1] and exp below never sees NaN.
inline float clamp_sigmoid_input(float x) noexcept {
  x = x == x ? x : 0.0f;  // false only for NaN
  x = x < -kSigmoidInputLimit ? -kSigmoidInputLimit : x;
  return x > kSigmoidInputLimit ? kSigmoidInputLimit : x;
}

// e^x for x in [-87, 87], within about 2 float ulp.
inline float network_exp(float x) noexcept {
  // n = round(x / ln 2): adding 1.5 * 2^23 pushes the fraction out of the
  // float (round to nearest), subtracting it gives the integer back.
  constexpr float round_shift = 12582912.0f;
  const float n = (x * 1.44269504088896341f + round_shift) - round_shift;
  // r = x - n ln2 in two parts (Cody & Waite) so that n * ln2_high is exact.
  constexpr float ln2_high = 0.693145751953125f;
  constexpr float ln2_low = 1.428606765330187045e-06f;
  const float r = (x - n * ln2_high) - n * ln2_low;  // |r| <= 0.347
  // e^r by its Taylor series to r^7: truncation error below 6e-9.
  float p = 1.0f / 5040.0f;
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  // 2^n built directly in the exponent field (n is in [-126, 126]).
  const auto biased = static_cast<std::int32_t>(n) + 127;
  const float scale = std::bit_cast<float>(static_cast<std::uint32_t>(biased) << 23);
  return p * scale;
}

// For x already in [-kSigmoidInputLimit, kSigmoidInputLimit]. The network
// clamps while summing and calls this in a separate, branch-free loop: with
// the clamp inside, GCC specialises the saturated cases into branches and the
// loop no longer vectorises.
inline float sigmoid_of_clamped(float x) noexcept {
  return 1.0f / (1.0f + network_exp(-kSigmoidSlope * x));
}

inline float steepened_sigmoid(float x) noexcept {
  return sigmoid_of_clamped(clamp_sigmoid_input(x));
}

// The exact function in double precision, for tests and documentation.
inline double reference_sigmoid(double x) noexcept { return 1.0 / (1.0 + std::exp(-4.9 * x)); }

}  // namespace dancevo::neat
