#pragma once
// Elementary functions built only from correctly rounded IEEE-754 operations,
// so that they give the same bits on every machine and standard library (the
// libm functions std::log / std::exp are not required to be correctly rounded
// and do differ between implementations).
namespace dancevo::neat {

// Natural logarithm of a positive finite x, within about 2 ulp of the true
// value. Used by Random::gaussian(), where portability matters, not speed.
double portable_log(double x) noexcept;

}  // namespace dancevo::neat
