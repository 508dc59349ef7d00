#include "neat/random.hpp"

#include <cmath>
#include <stdexcept>

#include "neat/portable_math.hpp"

namespace dancevo::neat {

namespace {

std::uint64_t rotate_left(std::uint64_t value, int bits) noexcept {
  return (value << bits) | (value >> (64 - bits));
}

// splitmix64: turns one seed word into well-mixed, never all-zero state words.
std::uint64_t splitmix64(std::uint64_t& x) noexcept {
  x += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

Random::Random(std::uint64_t seed) noexcept {
  for (auto& word : state_) word = splitmix64(seed);
}

Random Random::from_state(const State& state) {
  if (state == State{}) throw std::invalid_argument("random generator state must not be all zero");
  Random random;
  random.state_ = state;
  return random;
}

std::uint64_t Random::next_u64() noexcept {
  auto& s = state_;
  const std::uint64_t result = rotate_left(s[1] * 5, 7) * 9;
  const std::uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotate_left(s[3], 45);
  return result;
}

double Random::uniform() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

std::size_t Random::below(std::size_t count) {
  if (count == 0) throw std::invalid_argument("Random::below needs a positive count");
  const auto n = static_cast<std::uint64_t>(count);
  // 2^64 mod n: drawing below this threshold would favour the small residues.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t x = next_u64();
    if (x >= threshold) return static_cast<std::size_t>(x % n);
  }
}

double Random::gaussian() noexcept {
  for (;;) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double radius2 = u * u + v * v;
    if (radius2 > 0.0 && radius2 < 1.0) {
      return u * std::sqrt(-2.0 * portable_log(radius2) / radius2);
    }
  }
}

}  // namespace dancevo::neat
