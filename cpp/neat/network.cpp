#include "neat/network.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "neat/sigmoid.hpp"

namespace dancevo::neat {

namespace {

constexpr std::size_t kLanes = 4;

// One step: next[computed] from prev. Both buffers hold every node.
void propagate(const Network::Topology& t, const float* prev, float* next) {
  const std::size_t computed = t.row_begin.size() - 1;
  const std::uint32_t* rows = t.row_begin.data();
  const std::uint32_t* sources = t.sources.data();
  const float* weights = t.weights.data();
  float* sums = next + t.first_computed;
  for (std::size_t k = 0; k < computed; ++k) {
    float lane[kLanes] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (std::uint32_t j = rows[k]; j < rows[k + 1]; j += kLanes) {
      for (std::size_t l = 0; l < kLanes; ++l) lane[l] += weights[j + l] * prev[sources[j + l]];
    }
    sums[k] = clamp_sigmoid_input((lane[0] + lane[1]) + (lane[2] + lane[3]));
  }
  // A separate pass so that this loop vectorises over nodes.
  for (std::size_t k = 0; k < computed; ++k) sums[k] = sigmoid_of_clamped(sums[k]);
}

void check_inputs(std::size_t expected, std::size_t given) {
  if (expected != given) {
    throw std::invalid_argument("the network has " + std::to_string(expected) +
                                " inputs but was given " + std::to_string(given));
  }
}

}  // namespace

Network::Network(const Genome& genome) {
  if (const auto problem = find_genome_problem(genome)) {
    throw std::invalid_argument("cannot build a network: " + *problem);
  }
  const GenomeShape shape = genome.shape();
  inputs_ = shape.inputs;
  outputs_ = shape.outputs;
  node_ids_.reserve(genome.nodes.size());
  for (const auto& node : genome.nodes) node_ids_.push_back(node.id);

  // Nodes are sorted by id, so a node's activation index is its position.
  auto index_of = [this](NodeId id) {
    return static_cast<std::uint32_t>(std::lower_bound(node_ids_.begin(), node_ids_.end(), id) -
                                      node_ids_.begin());
  };
  const std::size_t first = inputs_ + 1;
  const std::size_t computed = node_ids_.size() - first;
  std::vector<std::vector<std::pair<std::uint32_t, float>>> incoming(computed);
  for (const auto& c : genome.connections) {
    if (!c.enabled) continue;
    // Weights beyond float's range (a file may hold 1e300) become its largest
    // value: converting them as they are would be undefined behaviour.
    constexpr double kFloatMax = std::numeric_limits<float>::max();
    incoming[index_of(c.target) - first].emplace_back(
        index_of(c.source), static_cast<float>(std::clamp(c.weight, -kFloatMax, kFloatMax)));
    ++connections_;
  }
  topology_.first_computed = first;
  topology_.row_begin.reserve(computed + 1);
  const auto bias = static_cast<std::uint32_t>(inputs_);
  for (auto& links : incoming) {
    std::sort(links.begin(), links.end());  // sequential reads of the activations
    while (links.size() % kLanes != 0) links.emplace_back(bias, 0.0f);  // adds exactly 0
    topology_.row_begin.push_back(static_cast<std::uint32_t>(topology_.sources.size()));
    for (const auto& [source, weight] : links) {
      topology_.sources.push_back(source);
      topology_.weights.push_back(weight);
    }
  }
  topology_.row_begin.push_back(static_cast<std::uint32_t>(topology_.sources.size()));
  current_.assign(node_ids_.size(), 0.0f);
  next_.assign(node_ids_.size(), 0.0f);
  reset();
}

void Network::reset() noexcept {
  std::fill(current_.begin(), current_.end(), 0.0f);
  std::fill(next_.begin(), next_.end(), 0.0f);
  current_[inputs_] = 1.0f;
  next_[inputs_] = 1.0f;
}

void Network::step(std::span<const float> inputs) {
  check_inputs(inputs_, inputs.size());
  std::copy(inputs.begin(), inputs.end(), current_.begin());
  propagate(topology_, current_.data(), next_.data());
  std::copy(inputs.begin(), inputs.end(), next_.begin());
  std::swap(current_, next_);
}

std::span<const float> Network::outputs() const noexcept {
  return std::span<const float>(current_).subspan(inputs_ + 1, outputs_);
}

std::vector<float> evaluate(const Network& network, const InputMatrix& inputs) {
  std::vector<float> result(inputs.steps() * network.output_count());
  evaluate_into(network, inputs, result);
  return result;
}

void evaluate_into(const Network& network, const InputMatrix& inputs, std::span<float> result) {
  const std::size_t input_count = network.input_count();
  check_inputs(input_count, inputs.channels());
  const std::size_t steps = inputs.steps();
  const std::size_t outputs = network.output_count();
  if (result.size() != steps * outputs) {
    throw std::invalid_argument(
        "the output buffer holds " + std::to_string(result.size()) +
        " floats, not steps x outputs = " + std::to_string(steps * outputs));
  }
  std::vector<float> current(network.node_count(), 0.0f);
  std::vector<float> next(network.node_count(), 0.0f);
  current[input_count] = 1.0f;
  next[input_count] = 1.0f;
  const auto& topology = network.topology();
  for (std::size_t step = 0; step < steps; ++step) {
    const float* row = inputs.values.data() + step * input_count;
    std::copy(row, row + input_count, current.begin());
    propagate(topology, current.data(), next.data());
    std::copy(next.begin() + static_cast<std::ptrdiff_t>(input_count + 1),
              next.begin() + static_cast<std::ptrdiff_t>(input_count + 1 + outputs),
              result.begin() + static_cast<std::ptrdiff_t>(step * outputs));
    std::swap(current, next);
  }
}

std::vector<std::vector<float>> evaluate(std::span<const Network> networks,
                                         const InputMatrix& inputs) {
  std::vector<std::vector<float>> results;
  results.reserve(networks.size());
  for (const auto& network : networks) results.push_back(evaluate(network, inputs));
  return results;
}

}  // namespace dancevo::neat
