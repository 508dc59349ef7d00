#include "neat/innovation_history.hpp"

namespace dancevo::neat {

InnovationHistory::InnovationHistory(const GenomeShape& shape) noexcept
    : InnovationHistory(first_hidden_node_id(shape), first_free_innovation(shape)) {}

InnovationHistory::InnovationHistory(NodeId next_node_id, Innovation next_innovation) noexcept
    : next_node_id_(next_node_id), next_innovation_(next_innovation) {}

void InnovationHistory::begin_generation() noexcept {
  connections_this_generation_.clear();
  splits_this_generation_.clear();
}

Innovation InnovationHistory::connection(NodeId source, NodeId target) {
  const auto [entry, added] =
      connections_this_generation_.try_emplace({source, target}, next_innovation_);
  if (added) ++next_innovation_;
  return entry->second;
}

SplitInnovation InnovationHistory::split(Innovation split_connection) {
  const auto found = splits_this_generation_.find(split_connection);
  if (found != splits_this_generation_.end()) return found->second;
  SplitInnovation made{fresh_node_id(), 0, 0};
  made.incoming = fresh_innovation();
  made.outgoing = fresh_innovation();
  splits_this_generation_.emplace(split_connection, made);
  return made;
}

}  // namespace dancevo::neat
