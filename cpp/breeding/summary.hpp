#pragma once
// What each dancer of the current generation is made of and where it comes
// from, for `dancevo population show` and the add-on's panel.
#include <array>
#include <cstddef>
#include <vector>

#include "neat/population.hpp"

namespace dancevo::breeding {

struct DancerSummary {
  std::size_t nodes = 0;
  std::size_t connections = 0;
  std::size_t enabled_connections = 0;
  std::vector<neat::SlotRef> parents;  // generation and 0-based slot; empty for a founder
  friend bool operator==(const DancerSummary&, const DancerSummary&) = default;
};

// The current generation's dancers, slot 0 first.
std::array<DancerSummary, neat::kPopulationSize> summarize(const neat::Population& population);

}  // namespace dancevo::breeding
