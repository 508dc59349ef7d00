#include "breeding/generations.hpp"

namespace dancevo::breeding {

std::optional<std::size_t> newest_child(const neat::Population& population) {
  std::optional<std::size_t> child;
  for (std::size_t g = 0; g < population.generation_count(); ++g)
    if (population.generation(g).parent == population.current_index()) child = g;
  return child;
}

bool go_back(neat::Population& population) {
  const auto parent = population.current().parent;
  if (parent) population.go_to(*parent);
  return parent.has_value();
}

bool go_forward(neat::Population& population) {
  const auto child = newest_child(population);
  if (child) population.go_to(*child);
  return child.has_value();
}

}  // namespace dancevo::breeding
