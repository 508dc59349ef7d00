#include "figures/stretch.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dancevo::figures {

Stretch stretch_of(const InputMatrix& song, std::optional<double> from_seconds,
                   std::optional<double> to_seconds) {
  return stretch_of(song.steps(), song.step_seconds, from_seconds, to_seconds);
}

Stretch stretch_of(std::size_t steps, double step_seconds, std::optional<double> from_seconds,
                   std::optional<double> to_seconds) {
  const double length = static_cast<double>(steps) * step_seconds;
  const double from = from_seconds.value_or(0.0);
  const double to = to_seconds.value_or(length);
  std::ostringstream what;
  what << "the stretch from " << from << " s to " << to << " s ";
  if (!std::isfinite(from) || !std::isfinite(to))
    throw std::invalid_argument(what.str() + "is not a pair of numbers");
  if (from < 0) throw std::invalid_argument(what.str() + "starts before the song");
  if (from >= length) {
    what << "is outside the song (" << length << " s long)";
    throw std::invalid_argument(what.str());
  }
  if (to <= from) throw std::invalid_argument(what.str() + "must start before it ends");
  const auto step_at = [&](double seconds) {
    return std::min(static_cast<std::size_t>(std::floor(seconds / step_seconds)), steps);
  };
  const Stretch stretch{step_at(from), step_at(std::min(to, length))};
  if (stretch.end_step <= stretch.first_step)
    throw std::invalid_argument(what.str() + "is shorter than one analysis step (" +
                                std::to_string(step_seconds) + " s)");
  return stretch;
}

}  // namespace dancevo::figures
