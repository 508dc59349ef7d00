#include "neat/portable_math.hpp"

#include <cmath>

namespace dancevo::neat {

double portable_log(double x) noexcept {
  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)); frexp is exact everywhere.
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // in [0.5, 1)
  if (mantissa < 0.70710678118654752440) {
    mantissa *= 2.0;
    exponent -= 1;
  }
  // log(m) = 2 atanh(z), z = (m - 1) / (m + 1), |z| <= 0.1716, so z^2 <= 0.0295
  // and the odd series 2 (z + z^3/3 + z^5/5 + ...) reaches double precision by
  // the z^25 term.
  const double z = (mantissa - 1.0) / (mantissa + 1.0);
  const double z2 = z * z;
  double series = 1.0 / 25.0;
  for (int k = 11; k >= 0; --k) series = series * z2 + 1.0 / static_cast<double>(2 * k + 1);
  const double log_mantissa = 2.0 * z * series;
  // ln 2 split in two so that e * ln2_high is exact for |e| < 2^11.
  constexpr double ln2_high = 0.693147180369123816490;
  constexpr double ln2_low = 1.90821492927058770002e-10;
  const double e = static_cast<double>(exponent);
  return e * ln2_high + (e * ln2_low + log_mantissa);
}

}  // namespace dancevo::neat
