#pragma once
// Every knob of NEAT in one place, defaults from Stanley & Miikkulainen (2002)
// where the paper gives a value and from the Dance Evolution brief otherwise.
// NEAT.md explains each choice. All probabilities are in [0, 1].
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace dancevo::neat {

struct MutationParameters {
  // The add-on's "mutation power" slider, 0..1. It sets how far weights move
  // through the calibrated step s = weight_step(power) (neat/mutation.hpp,
  // NEAT.md "Mutation power"); structural mutations do not depend on it.
  // Weight w of a mutated genome:
  //   perturbed (probability 1 - weight_replace_probability), uniformly as in
  //   the paper:
  //     w += s * perturbation_range * U(-1, 1)
  //   replaced (probability weight_replace_probability):
  //     w = (1 - s) * w + s * U(-replacement_range, replacement_range)
  // then clamped to [-weight_limit, weight_limit]. Power 0 leaves weights alone.
  double power = 0.5;
  double weight_mutation_probability = 0.8;  // paper: 80% of genomes
  double weight_replace_probability = 0.1;   // paper: 10% of their weights
  double perturbation_range = 1.0;
  double replacement_range = 1.0;
  double weight_limit = 8.0;

  double add_node_probability = 0.15;
  double add_connection_probability = 0.25;
  std::size_t add_connection_tries = 20;  // bounded search for a new pair
  bool allow_recurrent = true;            // recurrent links and self-loops
  double new_connection_weight_range = 1.0;

  // Not in the paper (its reference code has it): flips one gene's enabled flag.
  double toggle_enable_probability = 0.01;

  friend bool operator==(const MutationParameters&, const MutationParameters&) = default;
};

struct CrossoverParameters {
  // A matching gene disabled in exactly one parent is disabled in the child
  // with this probability (paper: 75%); disabled in both, it stays disabled.
  double disabled_gene_stays_disabled = 0.75;
  friend bool operator==(const CrossoverParameters&, const CrossoverParameters&) = default;
};

struct CompatibilityParameters {
  // delta = c1 E / N + c2 D / N + c3 W (paper, section 3.3 and 4.1).
  double excess_coefficient = 1.0;    // c1
  double disjoint_coefficient = 1.0;  // c2
  double weight_coefficient = 0.4;    // c3
  double threshold = 3.0;             // delta_t
  // N is the larger genome's gene count, or 1 when both have fewer genes.
  std::size_t small_genome_genes = 20;
  friend bool operator==(const CompatibilityParameters&, const CompatibilityParameters&) = default;
};

struct NeatParameters {
  MutationParameters mutation;
  CrossoverParameters crossover;
  CompatibilityParameters compatibility;
  double initial_weight_range = 1.0;  // weights of a new random dancer: U(-r, r)
  friend bool operator==(const NeatParameters&, const NeatParameters&) = default;
};

// What a parameter may hold. Probabilities lie in [0, 1]; ranges (and
// coefficients) are finite and >= 0; counts are whole numbers up to `max`
// (the most a file may ask for); flags are true or false.
enum class ParameterRule { probability, range, count, flag };

// One parameter as files and messages name it: the field `name` of the object
// `group` ("mutation", "crossover", "compatibility"), or of the top level when
// `group` is empty.
struct ParameterField {
  std::string_view group;
  std::string_view name;
  ParameterRule rule;
  std::uint64_t max = 0;  // counts only

  std::string full_name() const {  // "mutation.power"
    return group.empty() ? std::string(name) : std::string(group) + "." + std::string(name);
  }
};

// Every parameter, once, in the order files list them: calls
// visit(field, value) with `value` the member itself (double&, std::size_t& or
// bool&; const when `parameters` is). Checking (find_parameters_problem),
// reading and writing (formats/parameters_json.hpp) all walk this list, so a
// new parameter is added here and nowhere else.
template <typename Parameters, typename Visit>
requires std::same_as<std::remove_const_t<Parameters>, NeatParameters>
void for_each_parameter(Parameters& parameters, Visit&& visit) {
  using enum ParameterRule;
  const auto field = [&](std::string_view group, std::string_view name, ParameterRule rule,
                         auto& value, std::uint64_t max = 0) {
    visit(ParameterField{group, name, rule, max}, value);
  };
  auto& m = parameters.mutation;
  field("mutation", "power", probability, m.power);
  field("mutation", "weight_mutation_probability", probability, m.weight_mutation_probability);
  field("mutation", "weight_replace_probability", probability, m.weight_replace_probability);
  field("mutation", "perturbation_range", range, m.perturbation_range);
  field("mutation", "replacement_range", range, m.replacement_range);
  field("mutation", "weight_limit", range, m.weight_limit);
  field("mutation", "add_node_probability", probability, m.add_node_probability);
  field("mutation", "add_connection_probability", probability, m.add_connection_probability);
  field("mutation", "add_connection_tries", count, m.add_connection_tries, 1'000'000);
  field("mutation", "allow_recurrent", flag, m.allow_recurrent);
  field("mutation", "new_connection_weight_range", range, m.new_connection_weight_range);
  field("mutation", "toggle_enable_probability", probability, m.toggle_enable_probability);
  field("crossover", "disabled_gene_stays_disabled", probability,
        parameters.crossover.disabled_gene_stays_disabled);
  auto& c = parameters.compatibility;
  field("compatibility", "excess_coefficient", range, c.excess_coefficient);
  field("compatibility", "disjoint_coefficient", range, c.disjoint_coefficient);
  field("compatibility", "weight_coefficient", range, c.weight_coefficient);
  field("compatibility", "threshold", range, c.threshold);
  field("compatibility", "small_genome_genes", count, c.small_genome_genes, 1'000'000'000);
  field("", "initial_weight_range", range, parameters.initial_weight_range);
}

// Why the parameters are unusable (a probability outside [0, 1], a negative
// range, ...), or nullopt. Probabilities are checked before ranges.
std::optional<std::string> find_parameters_problem(const NeatParameters& parameters);

}  // namespace dancevo::neat
