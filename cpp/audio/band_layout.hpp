#pragma once
// Which FFT bins make each of the 15 subbands. The 16th input is the DC term.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace dancevo::audio {

enum class BandLayout {
  paper,  // the paper's ranges, [((N/15)i+4) fe/N, ((N/15)(i+1)+4) fe/N]: up to fe, mirror included
  log,    // 15 bands spaced logarithmically from 30 Hz to the Nyquist frequency
};

inline constexpr std::size_t kBandCount = 15;

// One band as weights on the bins of the half spectrum (0..N/2): a bin of the
// mirrored half (k > N/2) has the same magnitude as bin N-k, so it adds weight
// there instead of needing a complex FFT.
struct Band {
  std::vector<std::size_t> bins;
  std::vector<float> weights;
  double low_hz = 0;  // the band's nominal range, as the layout defines it
  double high_hz = 0;
};

struct Bands {
  BandLayout layout;
  std::array<Band, kBandCount> bands;
};

// Bands for an N-sample window at `sample_rate`.
Bands make_bands(BandLayout layout, std::size_t window, double sample_rate);

std::string to_string(BandLayout layout);
// Throws std::invalid_argument listing the valid names.
BandLayout band_layout_from_string(const std::string& name);

}  // namespace dancevo::audio
