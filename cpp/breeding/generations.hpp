#pragma once
// Walking the generation tree as the Back and Forward buttons do. A generation
// can have several children (breeding again from an earlier one starts a
// branch); forward leads to the newest.
#include <cstddef>
#include <optional>

#include "neat/population.hpp"

namespace dancevo::breeding {

// The newest generation bred from the current one, or nullopt.
std::optional<std::size_t> newest_child(const neat::Population& population);

// To the generation the current one was bred from; false (and no move) at the first.
bool go_back(neat::Population& population);
// To newest_child(); false (and no move) when there is none.
bool go_forward(neat::Population& population);

}  // namespace dancevo::breeding
