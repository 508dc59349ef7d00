#pragma once
// What each dancer of the current generation is made of and where it comes
// from, and the tree of every generation, for `dancevo population show` and
// the add-on's panel.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "motion/channel_map.hpp"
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

// One generation as the lineage shows it: how it was bred, from which, and what
// was bred from it.
struct GenerationSummary {
  std::optional<std::size_t> parent;
  neat::Breeding breeding = neat::Breeding::random;
  std::optional<std::size_t> pick;  // 0-based
  std::optional<double> power;
  // The body parts a graft or parts-mutation took or changed
  // (motion::part_names of its outputs, e.g. "arms"); "" for the others.
  std::string parts;
  std::vector<std::size_t> outputs;   // those parts' outputs (0-based, ascending)
  std::vector<std::size_t> children;  // generations bred from it, oldest first
  friend bool operator==(const GenerationSummary&, const GenerationSummary&) = default;
};

// Every generation, in creation order (parents before children).
std::vector<GenerationSummary> lineage(const neat::Population& population,
                                       const motion::ChannelMap& map);

}  // namespace dancevo::breeding
