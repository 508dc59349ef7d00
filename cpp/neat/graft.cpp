#include "neat/graft.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancevo::neat {

namespace {

// The nodes with an enabled path to one of `roots` (the roots included), ascending.
std::vector<NodeId> cone_of(const Genome& genome, const std::vector<NodeId>& roots) {
  std::vector<NodeId> cone = roots;
  std::sort(cone.begin(), cone.end());
  std::vector<NodeId> pending = roots;
  while (!pending.empty()) {
    const NodeId node = pending.back();
    pending.pop_back();
    for (const auto& c : genome.connections) {
      if (!c.enabled || c.target != node) continue;
      const auto at = std::lower_bound(cone.begin(), cone.end(), c.source);
      if (at != cone.end() && *at == c.source) continue;
      cone.insert(at, c.source);
      pending.push_back(c.source);
    }
  }
  return cone;
}

bool contains(const std::vector<NodeId>& sorted, NodeId id) {
  return std::binary_search(sorted.begin(), sorted.end(), id);
}

// Copies the cone of `roots` (outputs, which keep their ids as targets) from
// `from` into `into`. `copy_read_outputs`: outputs read as sources become
// hidden copies; `fresh_hidden`: hidden nodes get fresh ids (both in the old
// ids' order, copies first, so every node sums its links in the same order).
void copy_cone(const Genome& from, const std::vector<NodeId>& roots, bool copy_read_outputs,
               bool fresh_hidden, InnovationHistory& history, Genome& into) {
  const GenomeShape shape = from.shape();
  const std::vector<NodeId> cone = cone_of(from, roots);
  const auto is_output = [&shape](NodeId id) {
    return id >= output_node_id(shape, 0) && id < first_hidden_node_id(shape);
  };
  std::vector<bool> read(cone.size(), false);
  for (const auto& c : from.connections)
    if (c.enabled && contains(cone, c.target))
      read[static_cast<std::size_t>(std::lower_bound(cone.begin(), cone.end(), c.source) -
                                    cone.begin())] = true;

  std::map<NodeId, NodeId> source_id;  // the id a source is read from in the result
  if (copy_read_outputs)
    for (std::size_t i = 0; i < cone.size(); ++i)
      if (is_output(cone[i]) && read[i]) source_id[cone[i]] = history.fresh_node_id();
  std::map<NodeId, NodeId> hidden_id;
  for (const NodeId id : cone) {
    if (id < first_hidden_node_id(shape)) continue;
    hidden_id[id] = fresh_hidden ? history.fresh_node_id() : id;
    source_id[id] = hidden_id[id];
  }
  for (const auto& [old_id, copy] : source_id) into.nodes.push_back({copy, NodeKind::hidden});

  const auto read_as = [&source_id](NodeId id) {
    const auto found = source_id.find(id);
    return found == source_id.end() ? id : found->second;
  };
  const auto add = [&](const ConnectionGene& c, NodeId source, NodeId target) {
    const bool same = source == c.source && target == c.target;
    into.connections.push_back(
        {same ? c.innovation : history.fresh_innovation(), source, target, c.weight, true});
  };
  for (const auto& c : from.connections) {
    if (!c.enabled || !contains(cone, c.target)) continue;
    const NodeId source = read_as(c.source);
    if (is_output(c.target)) {
      if (std::find(roots.begin(), roots.end(), c.target) != roots.end()) add(c, source, c.target);
      if (copy_read_outputs && source_id.contains(c.target)) add(c, source, source_id[c.target]);
    } else {
      add(c, source, hidden_id.at(c.target));
    }
  }
}

}  // namespace

Genome graft(const Genome& host, const Genome& donor, std::span<const std::size_t> outputs,
             InnovationHistory& history) {
  const GenomeShape shape = host.shape();
  if (donor.shape() != shape)
    throw std::invalid_argument("a graft needs two dancers of the same inputs and outputs");
  if (outputs.empty()) throw std::invalid_argument("a graft needs at least one output");
  std::vector<bool> grafted(shape.outputs, false);
  for (const std::size_t output : outputs) {
    if (output >= shape.outputs)
      throw std::out_of_range("output " + std::to_string(output) + " is outside 0.." +
                              std::to_string(shape.outputs - 1));
    grafted[output] = true;
  }
  std::vector<NodeId> kept_roots, grafted_roots;
  for (std::size_t k = 0; k < shape.outputs; ++k)
    (grafted[k] ? grafted_roots : kept_roots).push_back(output_node_id(shape, k));

  // Does a cone read an output of the other side?
  const auto reads_other = [](const Genome& genome, const std::vector<NodeId>& roots,
                              const std::vector<NodeId>& others) {
    const std::vector<NodeId> cone = cone_of(genome, roots);
    return std::any_of(others.begin(), others.end(),
                       [&cone](NodeId id) { return contains(cone, id); });
  };

  Genome result;
  for (const auto& node : host.nodes)
    if (node.kind != NodeKind::hidden) result.nodes.push_back(node);
  // The host's kept part keeps its ids unless it reads a grafted output.
  const bool host_tangled = reads_other(host, kept_roots, grafted_roots);
  copy_cone(host, kept_roots, host_tangled, host_tangled, history, result);
  const bool donor_tangled = reads_other(donor, grafted_roots, kept_roots);
  copy_cone(donor, grafted_roots, donor_tangled, true, history, result);
  sort_genes(result);
  if (const auto problem = find_genome_problem(result))
    throw std::logic_error("graft made a broken genome: " + *problem);
  return result;
}

}  // namespace dancevo::neat
