#pragma once
// A sine the compiler can vectorise. std::sin is a library call per value, which
// keeps the loop over 34 channels scalar; this one is branch-free arithmetic, so
// a frame's channels are computed several at a time. Accurate to a few units in
// the last place for |x| up to about 1e4 radians (a phase reaches ~2,000 over a
// 4-minute song), and correct in shape up to |x| < 2^50.
#include <bit>
#include <cstdint>

namespace dancevo::motion::detail {

// 1 / (2k+1)!, signed, for the Taylor series of sin about 0.
constexpr double taylor_sine_coefficient(int power) {
  double factorial = 1.0;
  for (int i = 2; i <= power; ++i) factorial *= i;
  return ((power / 2) % 2 == 0 ? 1.0 : -1.0) / factorial;
}

inline double vectorizable_sine(double x) noexcept {
  constexpr double kInversePi = 0.318309886183790671537767526745028724;
  // pi split in two so that x - n * pi loses nothing to rounding for moderate n.
  constexpr double kPiHigh = 3.141592653589793115997963468544185162;
  constexpr double kPiLow = 1.224646799147353207173764029e-16;
  // Adding 1.5 * 2^52 rounds to an integer, which then sits in the low mantissa
  // bits: n's parity is the lowest bit, with no float-to-int conversion.
  constexpr double kRoundingShift = 6755399441055744.0;

  const double shifted = x * kInversePi + kRoundingShift;
  const double n = shifted - kRoundingShift;        // nearest integer to x / pi
  const double r = (x - n * kPiHigh) - n * kPiLow;  // in [-pi/2, pi/2]
  const std::uint64_t odd_n_sign = std::bit_cast<std::uint64_t>(shifted) << 63;

  // Taylor series to r^19: the first omitted term is below 3e-16 at |r| = pi/2.
  constexpr double c3 = taylor_sine_coefficient(3), c5 = taylor_sine_coefficient(5),
                   c7 = taylor_sine_coefficient(7), c9 = taylor_sine_coefficient(9),
                   c11 = taylor_sine_coefficient(11), c13 = taylor_sine_coefficient(13),
                   c15 = taylor_sine_coefficient(15), c17 = taylor_sine_coefficient(17),
                   c19 = taylor_sine_coefficient(19);
  const double r2 = r * r;
  const double p =
      c3 +
      r2 * (c5 +
            r2 * (c7 + r2 * (c9 + r2 * (c11 + r2 * (c13 + r2 * (c15 + r2 * (c17 + r2 * c19)))))));
  const double sine_r = r + r * r2 * p;

  // sin(r + n pi) = (-1)^n sin(r): flip the sign bit when n is odd.
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(sine_r) ^ odd_n_sign);
}

}  // namespace dancevo::motion::detail
