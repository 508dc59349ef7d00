#include "formats/parameters_json.hpp"

namespace dancevo::formats {

nlohmann::ordered_json parameters_to_json(const neat::NeatParameters& p) {
  const auto& m = p.mutation;
  const auto& c = p.compatibility;
  return {
      {"mutation",
       {{"power", m.power},
        {"weight_mutation_probability", m.weight_mutation_probability},
        {"weight_replace_probability", m.weight_replace_probability},
        {"perturbation_range", m.perturbation_range},
        {"replacement_range", m.replacement_range},
        {"weight_limit", m.weight_limit},
        {"add_node_probability", m.add_node_probability},
        {"add_connection_probability", m.add_connection_probability},
        {"add_connection_tries", m.add_connection_tries},
        {"allow_recurrent", m.allow_recurrent},
        {"new_connection_weight_range", m.new_connection_weight_range},
        {"toggle_enable_probability", m.toggle_enable_probability}}},
      {"crossover", {{"disabled_gene_stays_disabled", p.crossover.disabled_gene_stays_disabled}}},
      {"compatibility",
       {{"excess_coefficient", c.excess_coefficient},
        {"disjoint_coefficient", c.disjoint_coefficient},
        {"weight_coefficient", c.weight_coefficient},
        {"threshold", c.threshold},
        {"small_genome_genes", c.small_genome_genes}}},
      {"initial_weight_range", p.initial_weight_range},
  };
}

neat::NeatParameters parameters_from_json(const JsonReader& reader) {
  neat::NeatParameters p;
  const JsonReader m = reader.field("mutation");
  auto number = [](const JsonReader& in, const char* key) { return in.field(key).finite_number(); };
  p.mutation.power = number(m, "power");
  p.mutation.weight_mutation_probability = number(m, "weight_mutation_probability");
  p.mutation.weight_replace_probability = number(m, "weight_replace_probability");
  p.mutation.perturbation_range = number(m, "perturbation_range");
  p.mutation.replacement_range = number(m, "replacement_range");
  p.mutation.weight_limit = number(m, "weight_limit");
  p.mutation.add_node_probability = number(m, "add_node_probability");
  p.mutation.add_connection_probability = number(m, "add_connection_probability");
  p.mutation.add_connection_tries = m.field("add_connection_tries").unsigned_integer(1000000);
  p.mutation.allow_recurrent = m.field("allow_recurrent").boolean();
  p.mutation.new_connection_weight_range = number(m, "new_connection_weight_range");
  p.mutation.toggle_enable_probability = number(m, "toggle_enable_probability");
  const JsonReader x = reader.field("crossover");
  p.crossover.disabled_gene_stays_disabled = number(x, "disabled_gene_stays_disabled");
  const JsonReader c = reader.field("compatibility");
  p.compatibility.excess_coefficient = number(c, "excess_coefficient");
  p.compatibility.disjoint_coefficient = number(c, "disjoint_coefficient");
  p.compatibility.weight_coefficient = number(c, "weight_coefficient");
  p.compatibility.threshold = number(c, "threshold");
  p.compatibility.small_genome_genes = c.field("small_genome_genes").unsigned_integer(1000000000);
  p.initial_weight_range = number(reader, "initial_weight_range");
  if (const auto problem = find_parameters_problem(p)) reader.fail(*problem);
  return p;
}

}  // namespace dancevo::formats
