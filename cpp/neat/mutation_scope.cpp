#include "neat/mutation_scope.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dancevo::neat {

bool MutationScope::allows(NodeId target) const noexcept {
  return std::binary_search(targets.begin(), targets.end(), target);
}

MutationScope scope_of_outputs(const Genome& genome, std::span<const std::size_t> outputs) {
  const GenomeShape shape = genome.shape();
  std::vector<bool> chosen(shape.outputs, false);
  for (const std::size_t output : outputs) {
    if (output >= shape.outputs)
      throw std::out_of_range("output " + std::to_string(output) + " is outside 0.." +
                              std::to_string(shape.outputs - 1));
    chosen[output] = true;
  }
  // Walk back from the outputs left out along enabled links.
  std::vector<NodeId> protected_nodes;
  std::vector<NodeId> pending;
  for (std::size_t k = 0; k < shape.outputs; ++k)
    if (!chosen[k]) pending.push_back(output_node_id(shape, k));
  protected_nodes = pending;
  std::sort(protected_nodes.begin(), protected_nodes.end());
  while (!pending.empty()) {
    const NodeId node = pending.back();
    pending.pop_back();
    for (const auto& c : genome.connections) {
      if (!c.enabled || c.target != node) continue;
      const auto at = std::lower_bound(protected_nodes.begin(), protected_nodes.end(), c.source);
      if (at != protected_nodes.end() && *at == c.source) continue;
      protected_nodes.insert(at, c.source);
      pending.push_back(c.source);
    }
  }
  MutationScope scope;
  for (const auto& node : genome.nodes) {
    if (node.kind != NodeKind::hidden && node.kind != NodeKind::output) continue;
    if (!std::binary_search(protected_nodes.begin(), protected_nodes.end(), node.id))
      scope.targets.push_back(node.id);
  }
  return scope;  // nodes are sorted by id, so the targets are too
}

}  // namespace dancevo::neat
