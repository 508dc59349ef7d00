#pragma once
// The population's random generator: xoshiro256** (Blackman & Vigna), seeded
// through splitmix64, with hand-written distributions.
//
// WHY not <random>: std::mt19937_64 itself is fully specified, but the standard
// distributions (uniform_real_distribution, normal_distribution, ...) are not,
// so libstdc++, libc++ and MSVC give different numbers for the same seed. Every
// draw here uses only integer operations and correctly rounded IEEE-754
// arithmetic (+ - * / sqrt), so the same seed gives bit-identical results on any
// machine and standard library. The whole state is four 64-bit words, which
// makes saving and restoring it exact and trivial.
#include <array>
#include <cstddef>
#include <cstdint>

namespace dancevo::neat {

class Random {
 public:
  using State = std::array<std::uint64_t, 4>;

  // Any seed is fine, including 0: splitmix64 spreads it over the four words.
  explicit Random(std::uint64_t seed) noexcept;

  // Restores a generator saved with state(). Throws std::invalid_argument for
  // the all-zero state, which xoshiro can never leave (and never produces).
  static Random from_state(const State& state);
  const State& state() const noexcept { return state_; }

  // The raw 64-bit output.
  std::uint64_t next_u64() noexcept;

  // Uniform in [0, 1), from the top 53 bits: every value is a multiple of 2^-53.
  double uniform() noexcept;
  // Uniform in [low, high).
  double uniform(double low, double high) noexcept { return low + (high - low) * uniform(); }
  // Uniform integer in [0, count), without modulo bias (rejection). count > 0.
  std::size_t below(std::size_t count);
  // True with the given probability (<= 0: never, >= 1: always).
  bool chance(double probability) noexcept { return uniform() < probability; }
  // Standard normal, by Marsaglia's polar method with a portable logarithm.
  // The second value of each pair is dropped so that the state stays 4 words.
  double gaussian() noexcept;

  friend bool operator==(const Random&, const Random&) = default;

 private:
  Random() = default;
  State state_{};
};

}  // namespace dancevo::neat
