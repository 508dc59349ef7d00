#pragma once
// Two doubles side by side, for the lowest of many heights: GCC does not
// vectorise a running minimum of doubles on its own, so the loops that find
// one (a foot's sole points, a body part's points) are written on pairs (GCC's
// and Clang's vector extension: SSE2 on x86, plain pairs elsewhere). Each lane
// does the same products and sums as one value at a time, and
// `lowest_of(a, low)` is std::min's choice, so the lowest is the same to the bit.
#include <cstring>

namespace dancevo::grounding {

typedef double Pair __attribute__((vector_size(16)));

inline Pair load_pair(const double* at) noexcept {
  Pair pair;
  std::memcpy(&pair, at, sizeof pair);
  return pair;
}

inline void store_pair(double* at, const Pair& pair) noexcept {
  std::memcpy(at, &pair, sizeof pair);
}

// Each lane's std::min(low, a) (a where it is below, else low).
inline Pair lowest_of(const Pair& a, const Pair& low) noexcept { return a < low ? a : low; }

}  // namespace dancevo::grounding
