#pragma once
// A digest of every bit of some doubles (FNV-1a over their bytes): two runs
// agree on it only when they computed the same doubles, to the last bit.
#include <cstddef>
#include <span>

namespace dancevo::test {

class BitDigest {
 public:
  void add(std::span<const double> values) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (std::size_t i = 0; i < values.size_bytes(); ++i) hash_ = (hash_ ^ bytes[i]) * kPrime;
  }
  unsigned long long value() const noexcept { return hash_; }

 private:
  static constexpr unsigned long long kPrime = 1099511628211ull;
  unsigned long long hash_ = 14695981039346656037ull;
};

}  // namespace dancevo::test
