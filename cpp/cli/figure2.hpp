#pragma once
// The paper's Figure 2 for a stretch of a song: the energy of each input, its
// novelty (the ratio), and the pulse after the sigmoid and decay, one row of
// plots each, one lane per input, time in seconds along the bottom.
#include <filesystem>

#include "audio/pulse_analyzer.hpp"
#include "common/input_matrix.hpp"

namespace dancevo::cli {

struct Stretch {
  std::size_t first_step = 0;
  std::size_t end_step = 0;  // one past the last
};

// Writes a PNG (atomically); `beta`, the sigmoid's midpoint, scales the novelty row. Traces may be
// empty (MIDI songs): then only the inputs are drawn.
void write_figure2_png(const std::filesystem::path& png, const InputMatrix& pulses,
                       const audio::PulseTraces& traces, double beta, Stretch stretch,
                       const std::string& title);

}  // namespace dancevo::cli
