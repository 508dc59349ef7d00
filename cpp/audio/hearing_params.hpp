#pragma once
// Everything that decides how a song becomes the 16 audio inputs. A dancer
// file stores these, so a dancer bred on one way of hearing keeps it on the
// next song. The meaning of every field is in PULSES.md beside this file.
#include <cstddef>
#include <string>

#include "audio/band_layout.hpp"

namespace dancevo::audio {

// How surprising a window's band energy is, the x that goes into the sigmoid.
enum class Novelty {
  energy_ratio,  // the paper: E_t / mean(E over the previous `history` windows)
  log_flux,      // decibels above the recent mean of the same band, rectified
};

// The window each 1024-sample block is multiplied by before the FFT.
enum class Window {
  rectangular,  // the paper: the block as it is
  hann,         // tapers the block's ends, so low notes do not leak into the high bands
};

struct HearingParams {
  std::string preset = "paper";  // the name these values came from, for display
  BandLayout bands = BandLayout::paper;
  Window window = Window::rectangular;
  Novelty novelty = Novelty::energy_ratio;
  double alpha = 1.0;        // a: steepness of f(x) = 1/(1+exp(-a(x-b)))
  double beta = 6.0;         // b: the ratio at which f is one half
  double gamma = 0.8;        // g: decay per 1/43 s step, I_t = f(x_t) + g I_(t-1)
  std::size_t history = 43;  // windows in the running mean (43 windows = 1 s)
  // Log flux only: a band this many dB below the song's recent loudness (per
  // bin) counts as silent, so a quiet hiss does not twitch the dancers. 0: off.
  double quiet_below_db = 0;
};

// The paper's settings exactly.
HearingParams paper_preset();
// Our default for animators: hears drum onsets as well as aubio does (see PULSES.md).
HearingParams musical_preset();
// "paper" or "musical"; throws std::invalid_argument listing the names.
HearingParams preset_by_name(const std::string& name);

std::string to_string(Novelty novelty);
Novelty novelty_from_string(const std::string& name);
std::string to_string(Window window);
Window window_from_string(const std::string& name);

// Throws std::invalid_argument naming the first field out of range.
void validate(const HearingParams& params);

}  // namespace dancevo::audio
