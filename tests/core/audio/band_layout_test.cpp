#include "audio/band_layout.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

#include "common/input_matrix.hpp"

namespace dancevo::audio {
namespace {

double total_weight(const Bands& bands) {
  double sum = 0;
  for (const auto& band : bands.bands)
    sum += std::accumulate(band.weights.begin(), band.weights.end(), 0.0);
  return sum;
}

TEST(PaperBands, TileTheFullSpectrumFromBinFourWithTheMirror) {
  const Bands b = make_bands(BandLayout::paper, kWindowSize, kReferenceSampleRate);
  // Bins 4..1023 of the full spectrum, each counted once: 1020 in all.
  EXPECT_DOUBLE_EQ(total_weight(b), 1020.0);
  // Band 0 is [4, 72.27) -> bins 4..72; its range in Hz is the paper's.
  EXPECT_EQ(b.bands[0].bins.front(), 4u);
  EXPECT_EQ(b.bands[0].bins.back(), 72u);
  EXPECT_NEAR(b.bands[0].low_hz, 4 * 44100.0 / 1024, 1e-9);
  EXPECT_NEAR(b.bands[14].high_hz, (1024.0 + 4) * 44100.0 / 1024, 1e-9);
  // The last band lies wholly in the mirrored half: it folds onto bins 1..64.
  EXPECT_EQ(b.bands[14].bins.front(), 64u);
  for (std::size_t bin : b.bands[14].bins) EXPECT_LE(bin, 64u);
}

TEST(PaperBands, MirrorBandsShareTheirBins) {
  const Bands b = make_bands(BandLayout::paper, kWindowSize, kReferenceSampleRate);
  // Bin 100 (4.3 kHz) is in band 1 directly and in band 13 through bin 924.
  auto holds = [&](std::size_t band, std::size_t bin) {
    const auto& bins = b.bands[band].bins;
    return std::find(bins.begin(), bins.end(), bin) != bins.end();
  };
  EXPECT_TRUE(holds(1, 100));
  EXPECT_TRUE(holds(13, 100));
  for (std::size_t band : {0u, 2u, 3u, 7u, 12u, 14u}) EXPECT_FALSE(holds(band, 100)) << band;
}

TEST(LogBands, RiseFromThirtyHertzToNyquistWithoutGaps) {
  const Bands b = make_bands(BandLayout::log, kWindowSize, kReferenceSampleRate);
  EXPECT_EQ(b.bands[0].bins.front(), 1u);  // 30 Hz rounds to bin 1 (43 Hz); bin 0 is DC
  std::size_t next = 1;
  for (const auto& band : b.bands) {
    ASSERT_FALSE(band.bins.empty());
    for (std::size_t bin : band.bins) EXPECT_EQ(bin, next++);
    for (float w : band.weights) EXPECT_EQ(w, 1.0f);
  }
  EXPECT_EQ(next, kWindowSize / 2 + 1);  // up to and including the Nyquist bin
  // Widths grow: the top band is far wider than the bottom one.
  EXPECT_GT(b.bands[14].bins.size(), 100u);
}

TEST(BandLayoutNames, RoundTripAndRejectUnknown) {
  EXPECT_EQ(band_layout_from_string(to_string(BandLayout::paper)), BandLayout::paper);
  EXPECT_EQ(band_layout_from_string(to_string(BandLayout::log)), BandLayout::log);
  EXPECT_THROW(band_layout_from_string("mel"), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::audio
