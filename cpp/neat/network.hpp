#pragma once
// A dancer's brain: a genome compiled to flat arrays and stepped in time.
//
// Semantics (NEAT's recurrent activation, see NEAT.md):
// - Every node has an activation; inputs take the current InputMatrix row, the
//   bias is 1, hidden and output nodes start at 0 after reset().
// - step(inputs) first loads the inputs, then sets every hidden and output node
//   to sigmoid(sum of weight * activation of its source) using the activations
//   from BEFORE this step. A signal therefore travels one link per step: an
//   input wired straight to an output shows in the same step's outputs, through
//   one hidden node in the next step's. Recurrent links and self-loops simply
//   read last step's value.
// - Only enabled connections count. A node with none outputs sigmoid(0) = 0.5.
// - Sums are accumulated in float in a fixed order, and the sigmoid uses the
//   portable exp of sigmoid.hpp, so outputs are the same bits on every machine.
//
// Layout: each hidden/output node's incoming connections, sorted by source,
// stored contiguously (CSR) and padded to a multiple of 4 with zero weights, so
// the inner loop is four independent multiply-adds the compiler can vectorise.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/input_matrix.hpp"
#include "neat/genome.hpp"

namespace dancevo::neat {

class Network {
 public:
  // Throws std::invalid_argument when find_genome_problem() finds a problem.
  explicit Network(const Genome& genome);

  std::size_t input_count() const noexcept { return inputs_; }
  std::size_t output_count() const noexcept { return outputs_; }
  std::size_t node_count() const noexcept { return node_ids_.size(); }
  // Enabled connections: the work of one step, in connection updates.
  std::size_t connection_count() const noexcept { return connections_; }

  // Hidden and output activations back to 0 (bias 1, inputs 0).
  void reset() noexcept;
  // One time step; inputs.size() must equal input_count() (else
  // std::invalid_argument).
  void step(std::span<const float> inputs);
  // The outputs after the last step, in output order (node ids I+1 .. I+O).
  std::span<const float> outputs() const noexcept;
  // Every node's activation, in node id order (inputs, bias, outputs, hidden).
  std::span<const float> activations() const noexcept { return current_; }
  std::span<const NodeId> node_ids() const noexcept { return node_ids_; }

  // The compiled topology, for the evaluation kernel.
  struct Topology {
    std::size_t first_computed = 0;        // = inputs + 1
    std::vector<std::uint32_t> row_begin;  // per computed node, into sources/weights; +1 end
    std::vector<std::uint32_t> sources;    // activation index of each incoming link
    std::vector<float> weights;
  };
  const Topology& topology() const noexcept { return topology_; }

 private:
  std::size_t inputs_ = 0;
  std::size_t outputs_ = 0;
  std::size_t connections_ = 0;
  std::vector<NodeId> node_ids_;
  Topology topology_;
  std::vector<float> current_;
  std::vector<float> next_;
};

// A whole song in one call, starting from the reset state (the network's own
// state is not used or changed): steps x output_count() floats, row-major.
// Throws std::invalid_argument when the matrix's channel count differs from
// the network's input count.
std::vector<float> evaluate(const Network& network, const InputMatrix& inputs);

// The same into a buffer the caller owns (and may reuse from song to song:
// fresh memory costs a page fault per 4 KiB on first touch, which on some
// machines is as slow as the evaluation itself). out.size() must be
// inputs.steps() * network.output_count(), else std::invalid_argument.
void evaluate_into(const Network& network, const InputMatrix& inputs, std::span<float> out);

// The same for several dancers on one song: one result per network, in order.
std::vector<std::vector<float>> evaluate(std::span<const Network> networks,
                                         const InputMatrix& inputs);

}  // namespace dancevo::neat
