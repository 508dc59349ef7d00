#include "neat/genome.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "neat/random.hpp"

namespace dancevo::neat {

std::size_t Genome::count(NodeKind kind) const noexcept {
  return static_cast<std::size_t>(std::count_if(
      nodes.begin(), nodes.end(), [kind](const NodeGene& n) { return n.kind == kind; }));
}

std::size_t Genome::enabled_connection_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(connections.begin(), connections.end(),
                                                [](const ConnectionGene& c) { return c.enabled; }));
}

GenomeShape Genome::shape() const noexcept {
  return GenomeShape{count(NodeKind::input), count(NodeKind::output)};
}

bool Genome::has_node(NodeId id) const noexcept {
  return std::binary_search(nodes.begin(), nodes.end(), NodeGene{id, NodeKind::hidden},
                            [](const NodeGene& a, const NodeGene& b) { return a.id < b.id; });
}

const ConnectionGene* Genome::find_connection(NodeId source, NodeId target) const noexcept {
  for (const auto& c : connections) {
    if (c.source == source && c.target == target) return &c;
  }
  return nullptr;
}

Genome minimal_genome(const GenomeShape& shape, Random& random, double weight_range) {
  Genome genome;
  genome.nodes.reserve(shape.inputs + 1 + shape.outputs);
  for (std::size_t i = 0; i < shape.inputs; ++i) {
    genome.nodes.push_back({static_cast<NodeId>(i), NodeKind::input});
  }
  genome.nodes.push_back({bias_node_id(shape), NodeKind::bias});
  for (std::size_t k = 0; k < shape.outputs; ++k) {
    genome.nodes.push_back({output_node_id(shape, k), NodeKind::output});
  }
  genome.connections.reserve((shape.inputs + 1) * shape.outputs);
  for (std::size_t s = 0; s <= shape.inputs; ++s) {
    for (std::size_t k = 0; k < shape.outputs; ++k) {
      genome.connections.push_back({initial_innovation(shape, s, k), static_cast<NodeId>(s),
                                    output_node_id(shape, k),
                                    random.uniform(-weight_range, weight_range), true});
    }
  }
  return genome;
}

std::optional<std::string> find_genome_problem(const Genome& genome) {
  using std::to_string;
  const auto& nodes = genome.nodes;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (nodes[i].id == nodes[i - 1].id) return "duplicate node id " + to_string(nodes[i].id);
    if (nodes[i].id < nodes[i - 1].id) return "nodes are not sorted by id";
  }
  const GenomeShape shape = genome.shape();
  if (shape.inputs == 0) return "the genome has no input nodes";
  if (shape.outputs == 0) return "the genome has no output nodes";
  if (genome.count(NodeKind::bias) != 1) return "the genome must have exactly one bias node";
  // The layout: inputs, bias, outputs, then hidden nodes.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    NodeKind expected = NodeKind::hidden;
    if (i < shape.inputs) {
      expected = NodeKind::input;
    } else if (i == shape.inputs) {
      expected = NodeKind::bias;
    } else if (i <= shape.inputs + shape.outputs) {
      expected = NodeKind::output;
    }
    if (nodes[i].kind != expected) {
      return "node " + to_string(nodes[i].id) + " is out of the id layout (inputs 0.." +
             to_string(shape.inputs - 1) + ", bias " + to_string(shape.inputs) + ", outputs " +
             to_string(shape.inputs + 1) + ".." + to_string(shape.inputs + shape.outputs) +
             ", hidden above)";
    }
    if (expected != NodeKind::hidden && nodes[i].id != i) {
      return "node " + to_string(nodes[i].id) + " should have id " + to_string(i) +
             " in the id layout";
    }
  }

  std::set<std::pair<NodeId, NodeId>> pairs;
  const auto& connections = genome.connections;
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const auto& c = connections[i];
    const std::string name = "connection " + to_string(c.innovation);
    if (i > 0 && c.innovation == connections[i - 1].innovation) {
      return "duplicate innovation " + to_string(c.innovation);
    }
    if (i > 0 && c.innovation < connections[i - 1].innovation) {
      return "connections are not sorted by innovation";
    }
    if (!genome.has_node(c.source)) {
      return name + " comes from unknown node id " + to_string(c.source) + " (dangling connection)";
    }
    if (!genome.has_node(c.target)) {
      return name + " goes to unknown node id " + to_string(c.target) + " (dangling connection)";
    }
    if (c.target <= shape.inputs) {
      return name + " goes into input or bias node " + to_string(c.target) +
             ", which take no connections";
    }
    if (!std::isfinite(c.weight)) return name + " has a weight that is not finite";
    if (!pairs.emplace(c.source, c.target).second) {
      return "two connections from node " + to_string(c.source) + " to node " + to_string(c.target);
    }
  }
  return std::nullopt;
}

void sort_genes(Genome& genome) {
  std::stable_sort(genome.nodes.begin(), genome.nodes.end(),
                   [](const NodeGene& a, const NodeGene& b) { return a.id < b.id; });
  std::stable_sort(
      genome.connections.begin(), genome.connections.end(),
      [](const ConnectionGene& a, const ConnectionGene& b) { return a.innovation < b.innovation; });
}

}  // namespace dancevo::neat
