#pragma once
// A graft: a host dancer takes a donor's body parts (some of its outputs) and
// keeps the rest of itself. The grafted outputs compute exactly what the
// donor's do, and the others exactly what the host's do, bit for bit, on any
// song.
//
// How. Each output depends on its cone: the nodes with an enabled path to it.
// The result is the host's cone of the outputs it keeps plus the donor's cone
// of the grafted outputs, side by side, sharing only the inputs and the bias:
// - each node keeps its incoming enabled links, so it computes what it did;
// - the donor's hidden nodes get fresh ids (the host may use the same ids for
//   other nodes);
// - when a cone reads an output it does not own (the host's kept part reads a
//   grafted output, or the donor's grafted part a kept one, through a recurrent
//   link between parts), every output that cone reads becomes a hidden copy
//   with the same incoming links (it computes the same values), and the cone's
//   hidden nodes get fresh ids after them. The network sums a node's links in
//   the order of their sources' ids; fresh ids are handed out in the old ids'
//   order and above every output, so each node sums in the same order as before.
// Links keep their innovation numbers when neither end changed id, and get
// fresh ones otherwise. Disabled links of either cone are left out: they
// change nothing a dancer does.
#include <cstddef>
#include <span>

#include "neat/genome.hpp"
#include "neat/innovation_history.hpp"

namespace dancevo::neat {

// `outputs` are 0-based output indices. Throws std::invalid_argument when the
// two genomes differ in shape or no output is given, std::out_of_range for an
// output outside the shape.
Genome graft(const Genome& host, const Genome& donor, std::span<const std::size_t> outputs,
             InnovationHistory& history);

}  // namespace dancevo::neat
