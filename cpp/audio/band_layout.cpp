#include "audio/band_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dancevo::audio {

namespace {

// Adds bins [first, last) of the full spectrum, folding the mirrored half.
void add_full_spectrum_bins(Band& band, std::size_t first, std::size_t last, std::size_t window) {
  for (std::size_t k = first; k < last && k < window; ++k) {
    const std::size_t half = k <= window / 2 ? k : window - k;
    const auto at = std::find(band.bins.begin(), band.bins.end(), half);
    if (at == band.bins.end()) {
      band.bins.push_back(half);
      band.weights.push_back(1.0f);
    } else {
      band.weights[static_cast<std::size_t>(at - band.bins.begin())] += 1.0f;
    }
  }
}

Bands paper_bands(std::size_t window, double sample_rate) {
  Bands result{BandLayout::paper, {}};
  const double width = static_cast<double>(window) / static_cast<double>(kBandCount);
  const double hz_per_bin = sample_rate / static_cast<double>(window);
  for (std::size_t i = 0; i < kBandCount; ++i) {
    const double low = width * static_cast<double>(i) + 4;
    const double high = width * static_cast<double>(i + 1) + 4;
    // Bin k belongs to the band whose range holds it: low <= k < high. Rounding
    // both edges up makes the 15 bands tile bins 4..N-1 without gap or overlap;
    // the last range runs 4 bins past N-1, which do not exist.
    Band& band = result.bands[i];
    add_full_spectrum_bins(band, static_cast<std::size_t>(std::ceil(low)),
                           static_cast<std::size_t>(std::ceil(high)), window);
    band.low_hz = low * hz_per_bin;
    band.high_hz = high * hz_per_bin;
  }
  return result;
}

Bands log_bands(std::size_t window, double sample_rate) {
  Bands result{BandLayout::log, {}};
  const double hz_per_bin = sample_rate / static_cast<double>(window);
  const double low_hz = 30.0;
  const double nyquist = sample_rate / 2;
  const double step = std::pow(nyquist / low_hz, 1.0 / static_cast<double>(kBandCount));
  // Edges as bins; the lowest bands are narrower than a bin at 1024 samples, so
  // each band gets at least one bin of its own (bin 0 is the DC input).
  std::array<std::size_t, kBandCount + 1> edges{};
  edges[0] = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(low_hz / hz_per_bin)));
  for (std::size_t i = 1; i <= kBandCount; ++i) {
    const double hz = low_hz * std::pow(step, static_cast<double>(i));
    const auto bin = static_cast<std::size_t>(std::lround(hz / hz_per_bin));
    edges[i] = std::max(edges[i - 1] + 1, bin);
  }
  edges[kBandCount] = window / 2 + 1;  // the Nyquist bin closes the last band
  for (std::size_t i = 0; i < kBandCount; ++i) {
    Band& band = result.bands[i];
    add_full_spectrum_bins(band, edges[i], edges[i + 1], window);
    band.low_hz = static_cast<double>(edges[i]) * hz_per_bin;
    band.high_hz = static_cast<double>(edges[i + 1]) * hz_per_bin;
  }
  return result;
}

}  // namespace

Bands make_bands(BandLayout layout, std::size_t window, double sample_rate) {
  if (window < 2 * kBandCount + 8) throw std::invalid_argument("window too small for 15 bands");
  return layout == BandLayout::paper ? paper_bands(window, sample_rate)
                                     : log_bands(window, sample_rate);
}

std::string to_string(BandLayout layout) { return layout == BandLayout::paper ? "paper" : "log"; }

BandLayout band_layout_from_string(const std::string& name) {
  if (name == "paper") return BandLayout::paper;
  if (name == "log") return BandLayout::log;
  throw std::invalid_argument("unknown band layout '" + name + "' (choose paper or log)");
}

}  // namespace dancevo::audio
