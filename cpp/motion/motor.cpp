#include "motion/motor.hpp"

#include <algorithm>
#include <cmath>

namespace dancevo::motion {

double initial_phase(const Channel& channel) noexcept {
  const double rest_degrees = 0.0;
  const double where = (rest_degrees - channel.middle_degrees()) / channel.half_range_degrees();
  // Clamping is what sends a rest angle outside the limits to the nearest limit.
  return std::asin(std::clamp(where, -1.0, 1.0));
}

double angle_at_phase(const Channel& channel, double phase) noexcept {
  const double angle = channel.middle_degrees() + channel.half_range_degrees() * std::sin(phase);
  // Rounding could step a hair past a limit; a limit is a promise.
  return std::clamp(angle, channel.min_degrees, channel.max_degrees);
}

}  // namespace dancevo::motion
