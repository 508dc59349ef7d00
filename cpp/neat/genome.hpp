#pragma once
// A NEAT genome (Stanley & Miikkulainen 2002): node genes and connection genes.
//
// Node ids follow one fixed layout, which every genome, file and network relies
// on (see NEAT.md):
//   inputs  0 .. I-1          (one per InputMatrix column)
//   bias    I                 (always 1)
//   outputs I+1 .. I+O        (one per joint channel of the body driven)
//   hidden  I+O+1 and above   (handed out by the InnovationHistory)
// The minimal genome connects every input and the bias to every output; the
// connection from source index s (0..I, the bias being I) to output k has the
// innovation number s * O + k, so every population numbers its starting genes
// alike.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dancevo::neat {

class Random;

using NodeId = std::uint32_t;
using Innovation = std::uint64_t;

enum class NodeKind : std::uint8_t { input, bias, hidden, output };

struct NodeGene {
  NodeId id = 0;
  NodeKind kind = NodeKind::hidden;
  friend bool operator==(const NodeGene&, const NodeGene&) = default;
};

struct ConnectionGene {
  Innovation innovation = 0;
  NodeId source = 0;
  NodeId target = 0;
  double weight = 0.0;
  bool enabled = true;
  friend bool operator==(const ConnectionGene&, const ConnectionGene&) = default;
};

// NEAT knows no body: the counts come from what the networks hear and drive.
// A dancer's shape (the kind's inputs, one output per channel of the humanoid
// body, motion::kChannelCount) is formats::dancer_shape; zero counts are no
// shape at all, and a population refuses them.
struct GenomeShape {
  std::size_t inputs = 0;   // the InputMatrix channel count: 16 audio, 4 MIDI
  std::size_t outputs = 0;  // one per joint channel
  friend bool operator==(const GenomeShape&, const GenomeShape&) = default;
};

struct Genome {
  std::vector<NodeGene> nodes;              // sorted by id, ids unique
  std::vector<ConnectionGene> connections;  // sorted by innovation, innovations unique

  std::size_t count(NodeKind kind) const noexcept;
  std::size_t enabled_connection_count() const noexcept;
  GenomeShape shape() const noexcept;  // from the input and output node counts
  bool has_node(NodeId id) const noexcept;
  // The connection between the two nodes (enabled or not), or nullptr.
  const ConnectionGene* find_connection(NodeId source, NodeId target) const noexcept;

  friend bool operator==(const Genome&, const Genome&) = default;
};

// The fixed id layout.
constexpr NodeId bias_node_id(const GenomeShape& shape) noexcept {
  return static_cast<NodeId>(shape.inputs);
}
constexpr NodeId output_node_id(const GenomeShape& shape, std::size_t output) noexcept {
  return static_cast<NodeId>(shape.inputs + 1 + output);
}
constexpr NodeId first_hidden_node_id(const GenomeShape& shape) noexcept {
  return static_cast<NodeId>(shape.inputs + 1 + shape.outputs);
}
// source_index is 0..inputs-1 for an input and `inputs` for the bias.
constexpr Innovation initial_innovation(const GenomeShape& shape, std::size_t source_index,
                                        std::size_t output) noexcept {
  return static_cast<Innovation>(source_index * shape.outputs + output);
}
constexpr Innovation first_free_innovation(const GenomeShape& shape) noexcept {
  return static_cast<Innovation>((shape.inputs + 1) * shape.outputs);
}

// A new dancer: inputs and bias fully connected to the outputs, weights uniform
// in [-weight_range, weight_range). Audio (16 inputs): 51 nodes, 578
// connections; MIDI (4 inputs): 39 nodes, 170 connections.
Genome minimal_genome(const GenomeShape& shape, Random& random, double weight_range);

// Why the genome breaks the rules above (ids out of layout, duplicate ids or
// innovations, unsorted genes, a connection to an unknown node or into an input
// or the bias, two connections between the same pair, a weight that is not
// finite), or nullopt when it is sound. Every genome from a file goes through
// this before use.
std::optional<std::string> find_genome_problem(const Genome& genome);

// Puts nodes in id order and connections in innovation order (files may list
// them in any order).
void sort_genes(Genome& genome);

}  // namespace dancevo::neat
