#include "neat/population.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "neat/crossover.hpp"
#include "neat/graft.hpp"
#include "neat/mutation.hpp"

namespace dancevo::neat {

namespace {

// A mutant identical to its parent would waste one of only five slots, so
// mutation is repeated (a few times at most: at power 0 with no structural
// change drawn, nothing can change).
constexpr int kMutationRetries = 8;

void check_pick(std::size_t pick) {
  if (pick >= kPopulationSize) {
    throw std::out_of_range("pick " + std::to_string(pick) + " is outside 0.." +
                            std::to_string(kPopulationSize - 1));
  }
}

using Outputs = std::vector<std::size_t>;

// Outputs sorted, each once: how a generation records them.
Outputs ascending(std::span<const std::size_t> outputs) {
  Outputs sorted(outputs.begin(), outputs.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  return sorted;
}

// What a VariantChooser returned must name four distinct candidates.
void check_choice(std::span<const std::size_t> shown, std::size_t candidates) {
  std::vector<bool> taken(candidates, false);
  bool fine = shown.size() == kPopulationSize - 1;
  for (const std::size_t k : shown) {
    fine = fine && k < candidates && !taken[k];
    if (k < candidates) taken[k] = true;
  }
  if (!fine)
    throw std::invalid_argument("the variant choice must name " +
                                std::to_string(kPopulationSize - 1) + " distinct candidates of " +
                                std::to_string(candidates));
}

Genome mutant_of(const Genome& parent, InnovationHistory& history, Random& random,
                 const MutationParameters& parameters, const MutationScope* scope = nullptr) {
  Genome child = parent;
  // A retry starts from an unchanged child, so the parent's scope still holds.
  for (int attempt = 0; attempt < kMutationRetries && child == parent; ++attempt) {
    mutate(child, history, random, parameters, scope);
  }
  return child;
}

// Renumbers a founder into this population's history: hidden nodes get fresh
// ids (in their old order), connections between the fixed nodes keep or get
// their fixed numbers when they are input/bias -> output links, others share a
// number per node pair within this generation.
Genome renumber(const Genome& founder, const GenomeShape& shape, InnovationHistory& history) {
  std::map<NodeId, NodeId> new_id;
  Genome genome;
  for (const auto& node : founder.nodes) {
    NodeId id = node.id;
    if (node.kind == NodeKind::hidden) id = history.fresh_node_id();
    new_id[node.id] = id;
    genome.nodes.push_back({id, node.kind});
  }
  for (const auto& c : founder.connections) {
    const NodeId source = new_id.at(c.source);
    const NodeId target = new_id.at(c.target);
    const bool fixed = source <= bias_node_id(shape) && target < first_hidden_node_id(shape);
    const Innovation innovation =
        fixed ? initial_innovation(shape, source, target - output_node_id(shape, 0))
              : history.connection(source, target);
    genome.connections.push_back({innovation, source, target, c.weight, c.enabled});
  }
  sort_genes(genome);
  return genome;
}

std::string place(std::size_t generation, std::size_t slot) {
  return "generation " + std::to_string(generation) + ", slot " + std::to_string(slot) + ": ";
}

std::optional<std::string> find_generation_problem(const PopulationState& state, std::size_t g) {
  using std::to_string;
  const Generation& generation = state.generations[g];
  const std::string here = "generation " + to_string(g) + ": ";
  const bool first = g == 0;
  if (first && generation.parent) return here + "the first generation has no parent";
  if (!first && (!generation.parent || *generation.parent >= g)) {
    return here + "its parent must be an earlier generation";
  }
  const bool founding =
      generation.breeding == Breeding::random || generation.breeding == Breeding::founders;
  if (first != founding) {
    return here + (first ? "the first generation must be random or founders"
                         : "only the first generation can be random or founders");
  }
  if (!first && (!generation.pick || *generation.pick >= kPopulationSize)) {
    return here + "pick must be a slot 0.." + to_string(kPopulationSize - 1);
  }
  if (generation.power && !(*generation.power >= 0.0 && *generation.power <= 1.0)) {
    return here + "power must be between 0 and 1";
  }
  const bool graft = generation.breeding == Breeding::graft;
  const bool mutation = generation.breeding == Breeding::mutation;
  if (graft && generation.outputs.empty()) return here + "a graft names the outputs it grafted";
  if (!graft && !mutation && !generation.outputs.empty())
    return here + "only a graft or a parts-mutation names outputs";
  for (std::size_t i = 0; i < generation.outputs.size(); ++i) {
    if (generation.outputs[i] >= state.shape.outputs ||
        (i > 0 && generation.outputs[i] <= generation.outputs[i - 1])) {
      return here + "outputs must be ascending outputs 0.." + to_string(state.shape.outputs - 1);
    }
  }
  if (mutation && generation.outputs.size() == state.shape.outputs)
    return here + "a mutation of every output names none";
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    const Dancer& dancer = generation.dancers[s];
    if (const auto problem = find_genome_problem(dancer.genome)) return place(g, s) + *problem;
    if (dancer.genome.shape() != state.shape) {
      return place(g, s) + "the genome's input or output count differs from the population's";
    }
    for (const auto& node : dancer.genome.nodes) {
      if (node.id >= state.next_node_id) {
        return place(g, s) + "node id " + to_string(node.id) +
               " is not below the history's next node id";
      }
    }
    for (const auto& c : dancer.genome.connections) {
      if (c.innovation >= state.next_innovation) {
        return place(g, s) + "innovation " + to_string(c.innovation) +
               " is not below the history's next innovation";
      }
    }
    if (dancer.parents.size() > 2) return place(g, s) + "a dancer has at most two parents";
    for (const auto& parent : dancer.parents) {
      const bool earlier = parent.generation < g;
      const bool sibling = first && parent.generation == g && parent.slot != s;
      if (parent.slot >= kPopulationSize || !(earlier || sibling)) {
        return place(g, s) + "a parent must be a slot 0.." + to_string(kPopulationSize - 1) +
               " of an earlier generation";
      }
    }
  }
  return std::nullopt;
}

const PopulationState& checked(const PopulationState& state) {
  if (const auto problem = find_population_problem(state)) throw std::invalid_argument(*problem);
  return state;
}

}  // namespace

std::optional<std::string> find_population_problem(const PopulationState& state) {
  if (const auto problem = find_parameters_problem(state.parameters)) return problem;
  if (state.shape.inputs == 0 || state.shape.outputs == 0) {
    return "the population needs at least one input and one output";
  }
  if (state.random == Random::State{}) return "the random generator state is all zero";
  if (state.next_node_id < first_hidden_node_id(state.shape)) {
    return "the history's next node id is inside the fixed input/bias/output ids";
  }
  if (state.next_innovation < first_free_innovation(state.shape)) {
    return "the history's next innovation is inside the fixed numbers of the first links";
  }
  if (state.generations.empty()) return "the population has no generations";
  if (state.current >= state.generations.size()) {
    return "the current generation " + std::to_string(state.current) + " does not exist";
  }
  for (std::size_t g = 0; g < state.generations.size(); ++g) {
    if (const auto problem = find_generation_problem(state, g)) return problem;
  }
  return std::nullopt;
}

Population::Population(InputKind kind, const GenomeShape& shape, const NeatParameters& parameters,
                       std::uint64_t seed)
    : kind_(kind), shape_(shape), parameters_(parameters), random_(seed), history_(shape) {
  if (shape.inputs == 0 || shape.outputs == 0) {
    throw std::invalid_argument("a dancer needs at least one input and one output");
  }
  if (const auto problem = find_parameters_problem(parameters)) {
    throw std::invalid_argument(*problem);
  }
}

Population::Population(PopulationState state)
    : kind_(checked(state).kind),
      shape_(state.shape),
      parameters_(state.parameters),
      random_(Random::from_state(state.random)),
      history_(state.next_node_id, state.next_innovation),
      generations_(std::move(state.generations)),
      current_(state.current) {}

Population Population::random(InputKind kind, const GenomeShape& shape, std::uint64_t seed,
                              const NeatParameters& parameters) {
  Population population(kind, shape, parameters, seed);
  Generation first;
  first.breeding = Breeding::random;
  for (auto& dancer : first.dancers) {
    dancer.genome = minimal_genome(shape, population.random_, parameters.initial_weight_range);
  }
  population.generations_.push_back(std::move(first));
  return population;
}

Population Population::from_founders(InputKind kind, const GenomeShape& shape,
                                     std::span<const Genome> founders, std::uint64_t seed,
                                     const NeatParameters& parameters) {
  if (founders.empty() || founders.size() > kPopulationSize) {
    throw std::invalid_argument("a population starts from 1 to " + std::to_string(kPopulationSize) +
                                " dancers, not " + std::to_string(founders.size()));
  }
  Population population(kind, shape, parameters, seed);
  population.history_.begin_generation();
  Generation first;
  first.breeding = Breeding::founders;
  for (std::size_t f = 0; f < founders.size(); ++f) {
    if (const auto problem = find_genome_problem(founders[f])) {
      throw std::invalid_argument("dancer " + std::to_string(f) + ": " + *problem);
    }
    if (founders[f].shape() != shape) {
      throw std::invalid_argument("dancer " + std::to_string(f) +
                                  " has other input or output counts than the population");
    }
    first.dancers[f].genome = renumber(founders[f], shape, population.history_);
  }
  if (founders.size() < kPopulationSize) first.power = parameters.mutation.power;
  for (std::size_t slot = founders.size(); slot < kPopulationSize; ++slot) {
    const std::size_t source = (slot - founders.size()) % founders.size();
    first.dancers[slot].genome = mutant_of(first.dancers[source].genome, population.history_,
                                           population.random_, parameters.mutation);
    first.dancers[slot].parents = {SlotRef{0, source}};
  }
  population.generations_.push_back(std::move(first));
  return population;
}

PopulationState Population::state() const {
  return PopulationState{kind_,
                         shape_,
                         parameters_,
                         random_.state(),
                         history_.next_node_id(),
                         history_.next_innovation(),
                         generations_,
                         current_};
}

void Population::set_parameters(const NeatParameters& parameters) {
  if (const auto problem = find_parameters_problem(parameters)) {
    throw std::invalid_argument(*problem);
  }
  parameters_ = parameters;
}

void Population::go_to(std::size_t generation) {
  if (generation >= generations_.size()) {
    throw std::out_of_range("generation " + std::to_string(generation) + " does not exist");
  }
  current_ = generation;
}

const Generation& Population::mutate(std::size_t pick) {
  return mutate(pick, parameters_.mutation.power);
}

const Generation& Population::mutate(std::size_t pick, double power) {
  const std::array<const MutationScope*, kPopulationSize - 1> whole{};
  const std::vector<Candidate> candidates(kPopulationSize - 1, {{}, power});
  return mutate_scoped(pick, power, candidates, whole, nullptr, {});
}

const Generation& Population::mutate(std::size_t pick, double power,
                                     std::span<const std::size_t> outputs) {
  check_pick(pick);
  if (outputs.empty()) throw std::invalid_argument("a parts-mutation needs at least one output");
  const auto scope = scope_of(pick, outputs);
  std::array<const MutationScope*, kPopulationSize - 1> scopes{};
  scopes.fill(scope ? &*scope : nullptr);
  const std::vector<Candidate> candidates(
      kPopulationSize - 1, {std::vector<std::size_t>(outputs.begin(), outputs.end()), power});
  return mutate_scoped(pick, power, candidates, scopes, nullptr,
                       scope ? ascending(outputs) : Outputs{});
}

const Generation& Population::mutate_choosing(std::size_t pick, double power,
                                              std::span<const Candidate> candidates,
                                              const VariantChooser& choose) {
  check_pick(pick);
  if (candidates.size() < kPopulationSize - 1)
    throw std::invalid_argument("at least " + std::to_string(kPopulationSize - 1) +
                                " candidates are needed");
  // One scope per distinct list of outputs (a scope walks the whole network).
  std::map<std::vector<std::size_t>, std::optional<MutationScope>> distinct;
  for (const Candidate& candidate : candidates)
    if (!candidate.outputs.empty() && !distinct.contains(candidate.outputs))
      distinct.emplace(candidate.outputs, scope_of(pick, candidate.outputs));
  std::vector<const MutationScope*> scopes;
  scopes.reserve(candidates.size());
  for (const Candidate& candidate : candidates) {
    const auto found = distinct.find(candidate.outputs);
    scopes.push_back(found == distinct.end() || !found->second ? nullptr : &*found->second);
  }
  // The generation records what its candidates changed when they all changed
  // the same parts (a click's parts); candidates of different parts record none.
  const bool same = std::all_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
    return c.outputs == candidates.front().outputs;
  });
  return mutate_scoped(pick, power, candidates, scopes, &choose,
                       same && scopes.front() ? ascending(candidates.front().outputs) : Outputs{});
}

std::optional<MutationScope> Population::scope_of(std::size_t pick,
                                                  std::span<const std::size_t> outputs) const {
  std::vector<bool> chosen(shape_.outputs, false);
  for (const std::size_t output : outputs) {
    if (output >= shape_.outputs)
      throw std::out_of_range("output " + std::to_string(output) + " is outside 0.." +
                              std::to_string(shape_.outputs - 1));
    chosen[output] = true;
  }
  // Every output chosen is a whole-body mutation, drawn exactly as one.
  if (std::find(chosen.begin(), chosen.end(), false) == chosen.end()) return std::nullopt;
  return scope_of_outputs(current().dancers[pick].genome, outputs);
}

const Generation& Population::mutate_scoped(std::size_t pick, double power,
                                            std::span<const Candidate> candidates,
                                            std::span<const MutationScope* const> scopes,
                                            const VariantChooser* choose,
                                            std::vector<std::size_t> changed_outputs) {
  check_pick(pick);
  const auto valid = [](double p) { return p >= 0.0 && p <= 1.0; };
  if (!valid(power) || !std::all_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return valid(c.power) && valid(c.whole_body_power);
      })) {
    throw std::invalid_argument("mutation power must be between 0 and 1");
  }
  MutationParameters mutation = parameters_.mutation;
  // The whole body's weights alone (no structural change), for a candidate
  // that is first perturbed everywhere.
  MutationParameters weights_only = mutation;
  weights_only.add_node_probability = weights_only.add_connection_probability = 0.0;
  weights_only.toggle_enable_probability = 0.0;
  Generation next = begin_child(Breeding::mutation, pick);
  const Genome& picked = current().dancers[pick].genome;
  next.power = power;
  next.outputs = std::move(changed_outputs);
  // Drawn in slot order, so that four candidates taken as they come are
  // exactly the mutants a plain mutate() makes.
  std::vector<Genome> drawn;
  drawn.reserve(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    mutation.power = candidates[c].power;
    if (candidates[c].whole_body_power > 0.0) {
      // The same nodes and links as the pick's, so the pick's scope holds.
      weights_only.power = candidates[c].whole_body_power;
      const Genome perturbed = mutant_of(picked, history_, random_, weights_only);
      drawn.push_back(mutant_of(perturbed, history_, random_, mutation, scopes[c]));
    } else {
      drawn.push_back(mutant_of(picked, history_, random_, mutation, scopes[c]));
    }
  }
  std::vector<std::size_t> shown(kPopulationSize - 1);
  for (std::size_t k = 0; k < shown.size(); ++k) shown[k] = k;
  if (choose) shown = (*choose)(picked, drawn);
  check_choice(shown, drawn.size());
  auto variant = shown.begin();
  for (std::size_t slot = 0; slot < kPopulationSize; ++slot) {
    next.dancers[slot].genome = slot == pick ? picked : std::move(drawn[*variant++]);
    next.dancers[slot].parents = {SlotRef{current_, pick}};
  }
  return append(std::move(next));
}

const Generation& Population::crossover(std::size_t pick) {
  check_pick(pick);
  Generation next = begin_child(Breeding::crossover, pick);
  const Generation& from = current();
  for (std::size_t slot = 0; slot < kPopulationSize; ++slot) {
    if (slot == pick) {
      next.dancers[slot] = {from.dancers[pick].genome, {SlotRef{current_, pick}}};
      continue;
    }
    next.dancers[slot].genome = neat::crossover(
        from.dancers[pick].genome, from.dancers[slot].genome, random_, parameters_.crossover);
    next.dancers[slot].parents = {SlotRef{current_, pick}, SlotRef{current_, slot}};
  }
  return append(std::move(next));
}

const Generation& Population::graft(std::size_t pick, std::span<const std::size_t> outputs) {
  check_pick(pick);
  if (outputs.empty()) throw std::invalid_argument("a graft needs at least one output");
  const Outputs sorted = ascending(outputs);
  if (sorted.back() >= shape_.outputs)
    throw std::out_of_range("output " + std::to_string(sorted.back()) + " is outside 0.." +
                            std::to_string(shape_.outputs - 1));
  Generation next = begin_child(Breeding::graft, pick);
  next.outputs = sorted;
  const Generation& from = current();
  for (std::size_t slot = 0; slot < kPopulationSize; ++slot) {
    if (slot == pick) {
      next.dancers[slot] = {from.dancers[pick].genome, {SlotRef{current_, pick}}};
      continue;
    }
    next.dancers[slot].genome =
        neat::graft(from.dancers[slot].genome, from.dancers[pick].genome, sorted, history_);
    next.dancers[slot].parents = {SlotRef{current_, slot}, SlotRef{current_, pick}};
  }
  return append(std::move(next));
}

Generation Population::begin_child(Breeding breeding, std::size_t pick) {
  // One generation, one set of innovation numbers: the same structural change
  // made twice while breeding it gets the same number.
  history_.begin_generation();
  Generation next;
  next.parent = current_;
  next.breeding = breeding;
  next.pick = pick;
  return next;
}

const Generation& Population::append(Generation generation) {
  generations_.push_back(std::move(generation));
  current_ = generations_.size() - 1;
  return generations_.back();
}

const Generation& Population::load(std::size_t slot, const Genome& dancer) {
  check_pick(slot);
  if (const auto problem = find_genome_problem(dancer)) throw std::invalid_argument(*problem);
  if (dancer.shape() != shape_) {
    throw std::invalid_argument("the dancer has other input or output counts than the population");
  }
  Generation next = begin_child(Breeding::loaded, slot);
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    if (s == slot) {
      next.dancers[s].genome = renumber(dancer, shape_, history_);
    } else {
      next.dancers[s] = {current().dancers[s].genome, {SlotRef{current_, s}}};
    }
  }
  return append(std::move(next));
}

}  // namespace dancevo::neat
