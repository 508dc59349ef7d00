#pragma once
// A stretch of a song in analysis steps, from seconds, checked against the song.
#include <cstddef>
#include <optional>

#include "common/input_matrix.hpp"

namespace dancevo::figures {

struct Stretch {
  std::size_t first_step = 0;
  std::size_t end_step = 0;  // one past the last
};

// The steps from `from_seconds` (default: the start) to `to_seconds` (default:
// the end); an end past the song's is cut to the song's end. Throws
// std::invalid_argument saying why for a stretch that is empty, reversed, not a
// number, shorter than one step or starts at or after the song's end.
Stretch stretch_of(const InputMatrix& song, std::optional<double> from_seconds,
                   std::optional<double> to_seconds);
// The same for a song of `steps` steps of `step_seconds`.
Stretch stretch_of(std::size_t steps, double step_seconds, std::optional<double> from_seconds,
                   std::optional<double> to_seconds);

}  // namespace dancevo::figures
