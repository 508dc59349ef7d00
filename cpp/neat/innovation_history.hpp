#pragma once
// Innovation numbers and hidden node ids for a population (NEAT's historical
// markings). The counters only grow, across all generations and all branches of
// the generation tree, so a number never means two different things.
//
// Within one generation (between two begin_generation() calls) the same
// structural change gets the same numbers: adding the connection a -> b twice
// gives one innovation, and splitting the same connection twice gives the same
// new node id and the same two new innovations, as the paper prescribes. The
// per-generation table is not part of the saved state: the population starts a
// new generation before each breeding step, so it is always empty between them.
#include <map>
#include <utility>

#include "neat/genome.hpp"

namespace dancevo::neat {

struct SplitInnovation {
  NodeId node = 0;          // the new hidden node
  Innovation incoming = 0;  // source -> node, weight 1
  Innovation outgoing = 0;  // node -> target, the old weight
};

class InnovationHistory {
 public:
  // Counters just past the minimal genome's fixed numbering.
  explicit InnovationHistory(const GenomeShape& shape) noexcept;
  // Counters restored from a file.
  InnovationHistory(NodeId next_node_id, Innovation next_innovation) noexcept;

  // Forgets this generation's structural changes; the counters stay.
  void begin_generation() noexcept;

  // The innovation for a new connection source -> target.
  Innovation connection(NodeId source, NodeId target);
  // The node and innovations for splitting the connection `split`.
  SplitInnovation split(Innovation split_connection);
  // Numbers nobody else has, for changes that must not be shared.
  Innovation fresh_innovation() noexcept { return next_innovation_++; }
  NodeId fresh_node_id() noexcept { return next_node_id_++; }

  NodeId next_node_id() const noexcept { return next_node_id_; }
  Innovation next_innovation() const noexcept { return next_innovation_; }

  friend bool operator==(const InnovationHistory&, const InnovationHistory&) = default;

 private:
  NodeId next_node_id_;
  Innovation next_innovation_;
  std::map<std::pair<NodeId, NodeId>, Innovation> connections_this_generation_;
  std::map<Innovation, SplitInnovation> splits_this_generation_;
};

}  // namespace dancevo::neat
