#include "neat/mutation.hpp"

#include <algorithm>
#include <vector>

namespace dancevo::neat {

namespace {

void insert_node(Genome& genome, NodeGene node) {
  const auto at =
      std::lower_bound(genome.nodes.begin(), genome.nodes.end(), node,
                       [](const NodeGene& a, const NodeGene& b) { return a.id < b.id; });
  genome.nodes.insert(at, node);
}

void insert_connection(Genome& genome, const ConnectionGene& connection) {
  auto& genes = genome.connections;
  // New innovations are usually the largest, so this is normally a push_back.
  const auto at = std::lower_bound(
      genes.begin(), genes.end(), connection,
      [](const ConnectionGene& a, const ConnectionGene& b) { return a.innovation < b.innovation; });
  genes.insert(at, connection);
}

bool has_innovation(const Genome& genome, Innovation innovation) {
  return std::binary_search(
      genome.connections.begin(), genome.connections.end(), ConnectionGene{innovation},
      [](const ConnectionGene& a, const ConnectionGene& b) { return a.innovation < b.innovation; });
}

// Would source -> target close a cycle, i.e. can target already reach source?
bool reaches(const Genome& genome, NodeId from, NodeId to) {
  std::vector<NodeId> pending{from};
  std::vector<NodeId> seen{from};
  while (!pending.empty()) {
    const NodeId node = pending.back();
    pending.pop_back();
    if (node == to) return true;
    for (const auto& c : genome.connections) {
      if (c.enabled && c.source == node &&
          std::find(seen.begin(), seen.end(), c.target) == seen.end()) {
        seen.push_back(c.target);
        pending.push_back(c.target);
      }
    }
  }
  return false;
}

// Whether a link into `target` may change: always, without a scope.
bool in_scope(const MutationScope* scope, NodeId target) {
  return scope == nullptr || scope->allows(target);
}

}  // namespace

double weight_step(double power) noexcept {
  // Nearly linear near 0 (fine steps at the bottom of the slider), steeper
  // towards 1; its slope 0.105 - 0.27 p + 0.99 p^2 is positive everywhere.
  return power * (0.105 + power * (-0.135 + 0.33 * power));
}

void mutate_weights(Genome& genome, Random& random, const MutationParameters& p,
                    const MutationScope* scope) {
  const double step = weight_step(p.power);
  for (auto& c : genome.connections) {
    if (!in_scope(scope, c.target)) continue;
    double w = c.weight;
    if (random.chance(p.weight_replace_probability)) {
      const double fresh = random.uniform(-p.replacement_range, p.replacement_range);
      w = (1.0 - step) * w + step * fresh;
    } else {
      w += step * p.perturbation_range * random.uniform(-1.0, 1.0);
    }
    c.weight = std::clamp(w, -p.weight_limit, p.weight_limit);
  }
}

bool add_node(Genome& genome, InnovationHistory& history, Random& random,
              const MutationScope* scope) {
  const auto splittable = [scope](const ConnectionGene& c) {
    return c.enabled && in_scope(scope, c.target);
  };
  const auto enabled = static_cast<std::size_t>(
      std::count_if(genome.connections.begin(), genome.connections.end(), splittable));
  if (enabled == 0) return false;
  std::size_t chosen = random.below(enabled);
  auto old = std::find_if(
      genome.connections.begin(), genome.connections.end(),
      [&chosen, &splittable](const ConnectionGene& c) { return splittable(c) && chosen-- == 0; });
  old->enabled = false;
  const ConnectionGene split = *old;  // copied: the inserts below move the genes

  SplitInnovation made = history.split(split.innovation);
  // The same split already happened in this genome's ancestry within this
  // generation cannot share numbers with it; take fresh ones (defensive: the
  // population breeds each child from the previous generation only).
  if (genome.has_node(made.node) || has_innovation(genome, made.incoming) ||
      has_innovation(genome, made.outgoing)) {
    made = {history.fresh_node_id(), history.fresh_innovation(), history.fresh_innovation()};
  }
  insert_node(genome, {made.node, NodeKind::hidden});
  insert_connection(genome, {made.incoming, split.source, made.node, 1.0, true});
  insert_connection(genome, {made.outgoing, made.node, split.target, split.weight, true});
  return true;
}

bool add_connection(Genome& genome, InnovationHistory& history, Random& random,
                    const MutationParameters& p, const MutationScope* scope) {
  const std::size_t inputs_and_bias = genome.count(NodeKind::input) + 1;
  if (genome.nodes.size() <= inputs_and_bias) return false;
  const std::size_t targets =
      scope != nullptr ? scope->targets.size() : genome.nodes.size() - inputs_and_bias;
  if (targets == 0) return false;
  for (std::size_t attempt = 0; attempt < p.add_connection_tries; ++attempt) {
    const NodeId source = genome.nodes[random.below(genome.nodes.size())].id;
    const std::size_t drawn = random.below(targets);
    const NodeId target =
        scope != nullptr ? scope->targets[drawn] : genome.nodes[inputs_and_bias + drawn].id;
    if (genome.find_connection(source, target) != nullptr) continue;
    if (!p.allow_recurrent && (source == target || reaches(genome, target, source))) continue;
    Innovation innovation = history.connection(source, target);
    if (has_innovation(genome, innovation)) innovation = history.fresh_innovation();
    const double weight =
        random.uniform(-p.new_connection_weight_range, p.new_connection_weight_range);
    insert_connection(genome, {innovation, source, target, weight, true});
    return true;
  }
  return false;
}

bool toggle_enable(Genome& genome, Random& random, const MutationScope* scope) {
  if (scope == nullptr) {
    if (genome.connections.empty()) return false;
    auto& gene = genome.connections[random.below(genome.connections.size())];
    gene.enabled = !gene.enabled;
    return true;
  }
  const auto togglable = [scope](const ConnectionGene& c) { return scope->allows(c.target); };
  const auto count = static_cast<std::size_t>(
      std::count_if(genome.connections.begin(), genome.connections.end(), togglable));
  if (count == 0) return false;
  std::size_t chosen = random.below(count);
  auto gene = std::find_if(
      genome.connections.begin(), genome.connections.end(),
      [&chosen, &togglable](const ConnectionGene& c) { return togglable(c) && chosen-- == 0; });
  gene->enabled = !gene->enabled;
  return true;
}

MutationSummary mutate(Genome& genome, InnovationHistory& history, Random& random,
                       const MutationParameters& p, const MutationScope* scope) {
  // The scope is computed once: no change below can make a node in scope reach
  // a protected one (mutation_scope.hpp), so it holds for every part.
  MutationSummary summary;
  if (random.chance(p.weight_mutation_probability)) {
    mutate_weights(genome, random, p, scope);
    summary.weights_mutated = true;
  }
  if (random.chance(p.toggle_enable_probability))
    summary.toggled = toggle_enable(genome, random, scope);
  if (random.chance(p.add_connection_probability)) {
    summary.connection_added = add_connection(genome, history, random, p, scope);
  }
  if (random.chance(p.add_node_probability))
    summary.node_added = add_node(genome, history, random, scope);
  return summary;
}

}  // namespace dancevo::neat
