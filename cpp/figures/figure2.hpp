#pragma once
// The paper's Figure 2 for a stretch of a song: the energy of each input, its
// novelty (the ratio), and the pulse after the sigmoid and decay, one row of
// plots each, one lane per input, time in seconds along the bottom.
#include <filesystem>
#include <string>

#include "audio/pulse_analyzer.hpp"
#include "common/input_matrix.hpp"
#include "figures/picture.hpp"
#include "figures/stretch.hpp"

namespace dancevo::figures {

// `beta`, the sigmoid's midpoint, scales the novelty row. A MIDI song has no
// traces: only its inputs are drawn. Throws std::invalid_argument for a stretch
// not inside the song or an audio song heard without traces (keep_traces).
// The picture is 1400 pixels wide; its height grows with the number of inputs.
Picture draw_figure2(const InputMatrix& pulses, const audio::PulseTraces& traces, double beta,
                     Stretch stretch, const std::string& title);

// The same as a PNG file, written atomically (InputError naming the file on failure).
void write_figure2_png(const std::filesystem::path& png, const InputMatrix& pulses,
                       const audio::PulseTraces& traces, double beta, Stretch stretch,
                       const std::string& title);

}  // namespace dancevo::figures
