#include "neat/parameters.hpp"

#include <cmath>
#include <utility>

namespace dancevo::neat {

namespace {

bool is_probability(double value) { return std::isfinite(value) && value >= 0.0 && value <= 1.0; }
bool is_range(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

std::optional<std::string> find_parameters_problem(const NeatParameters& p) {
  const auto& m = p.mutation;
  const std::pair<const char*, double> probabilities[] = {
      {"mutation.power", m.power},
      {"mutation.weight_mutation_probability", m.weight_mutation_probability},
      {"mutation.weight_replace_probability", m.weight_replace_probability},
      {"mutation.add_node_probability", m.add_node_probability},
      {"mutation.add_connection_probability", m.add_connection_probability},
      {"mutation.toggle_enable_probability", m.toggle_enable_probability},
      {"crossover.disabled_gene_stays_disabled", p.crossover.disabled_gene_stays_disabled},
  };
  for (const auto& [name, value] : probabilities) {
    if (!is_probability(value)) return std::string(name) + " must be between 0 and 1";
  }
  const std::pair<const char*, double> ranges[] = {
      {"mutation.perturbation_range", m.perturbation_range},
      {"mutation.replacement_range", m.replacement_range},
      {"mutation.weight_limit", m.weight_limit},
      {"mutation.new_connection_weight_range", m.new_connection_weight_range},
      {"compatibility.excess_coefficient", p.compatibility.excess_coefficient},
      {"compatibility.disjoint_coefficient", p.compatibility.disjoint_coefficient},
      {"compatibility.weight_coefficient", p.compatibility.weight_coefficient},
      {"compatibility.threshold", p.compatibility.threshold},
      {"initial_weight_range", p.initial_weight_range},
  };
  for (const auto& [name, value] : ranges) {
    if (!is_range(value)) return std::string(name) + " must be a finite number >= 0";
  }
  return std::nullopt;
}

}  // namespace dancevo::neat
