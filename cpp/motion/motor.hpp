#pragma once
// The motor model of Dubbin & Stanley (2010): a network output sets how fast a
// joint swings, not where it is. Each output o in [0, 1] becomes a phase rate in
// [-kMaxPhaseRate, +kMaxPhaseRate] radians per reference step; the phase
// accumulates, and the joint follows a sine of it between its limits:
//
//   rate  = (2 o - 1) * kMaxPhaseRate                 (o = 0.5 holds the joint still)
//   phase += rate * step_seconds / kStepSeconds        (per network step)
//   angle = middle + half_range * sin(phase)           (degrees, within [min, max])
//
// So a stronger activation means faster motion, and a rate that changes sign
// turns the motion back. Scaling by the step's length keeps the speed in radians
// per second the same whatever step the song was cut into.
#include "common/input_matrix.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::motion {

// Radians of phase per reference step (kStepSeconds = 1024 / 44100 s) at full
// activation, the paper's value.
inline constexpr double kMaxPhaseRate = 0.2;

// The phase rate, in radians per reference step, of one output in [0, 1].
constexpr double phase_rate(float output) noexcept {
  return (2.0 * static_cast<double>(output) - 1.0) * kMaxPhaseRate;
}

// The phase every channel starts from, so that the first frame is the rest pose:
// asin((0 - middle) / half_range), which puts the angle at 0 when 0 lies within
// [min, max], and at the limit nearest to 0 (phase -pi/2 or +pi/2) otherwise.
double initial_phase(const Channel& channel) noexcept;

// The angle, in degrees, that `channel` takes at `phase`.
double angle_at_phase(const Channel& channel, double phase) noexcept;

}  // namespace dancevo::motion
