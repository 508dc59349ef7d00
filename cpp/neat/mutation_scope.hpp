#pragma once
// The part of a network a parts-mutation may change, so that the outputs it
// leaves out behave exactly as before, bit for bit, on any song.
//
// A node's activation depends on every node with an enabled path to it. Let
// `protected` be the nodes with an enabled path to an output left out (those
// outputs included). Every other hidden or output node is in scope: nothing
// downstream of it is protected. A scoped mutation changes only links whose
// target is in scope (their weights, their enabled flags), adds links only into
// nodes in scope (from any source: a new link s -> t only adds paths into t's
// descendants, all in scope) and splits only links into nodes in scope (the new
// node feeds only that node). So no protected node gains, loses or changes an
// incoming link, and the protected part computes exactly what it did: the
// network sums each node's links in the same order, since no id changes.
//
// A chosen output that feeds an output left out (through a recurrent link) is
// protected too and stays as it was; the chosen outputs that are free change.
#include <cstddef>
#include <span>
#include <vector>

#include "neat/genome.hpp"

namespace dancevo::neat {

struct MutationScope {
  std::vector<NodeId> targets;  // hidden and output nodes in scope, ascending

  bool allows(NodeId target) const noexcept;
};

// The scope of a mutation of `outputs` (0-based output indices) in `genome`.
// Throws std::out_of_range for an output index outside the genome's outputs.
MutationScope scope_of_outputs(const Genome& genome, std::span<const std::size_t> outputs);

}  // namespace dancevo::neat
