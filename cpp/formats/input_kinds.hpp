#pragma once
// The input kinds as files name them, the input count each kind has, and so
// the shape of a dancer of each kind.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "common/input_matrix.hpp"
#include "neat/genome.hpp"

namespace dancevo::formats {

// "audio" or "midi".
std::string_view input_kind_name(InputKind kind) noexcept;
std::optional<InputKind> input_kind_from_name(std::string_view name) noexcept;

// What every dancer of a kind hears: 16 audio pulses or 4 MIDI inputs (the
// paper's two setups). Files are checked against this.
std::size_t standard_input_count(InputKind kind) noexcept;

// A dancer of the kind: its standard inputs and one output per channel of the
// humanoid body (motion::kChannelCount, the one home of that number).
neat::GenomeShape dancer_shape(InputKind kind) noexcept;

}  // namespace dancevo::formats
