#include "audio/pulse_analyzer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "signals.hpp"

namespace dancevo::audio {
namespace {

InputMatrix analyse(const std::vector<float>& samples, const HearingParams& params) {
  PulseAnalyzer analyzer(params);
  // Odd block sizes: the stream must not care how it is fed.
  for (std::size_t at = 0; at < samples.size(); at += 777)
    analyzer.push(std::span<const float>(samples).subspan(
        at, std::min<std::size_t>(777, samples.size() - at)));
  return analyzer.take_pulses();
}

std::vector<float> silence_then(std::vector<float> tail, std::size_t silent_windows) {
  std::vector<float> x(silent_windows * kWindowSize, 0.0f);
  x.insert(x.end(), tail.begin(), tail.end());
  return x;
}

// Which inputs fire (pulse above one half) at the step the tone starts.
std::vector<std::size_t> lit_at(const InputMatrix& m, std::size_t step) {
  std::vector<std::size_t> lit;
  for (std::size_t c = 0; c < m.channels(); ++c)
    if (m.row(step)[c] > 0.5f) lit.push_back(c);
  return lit;
}

TEST(PulseAnalyzer, OneRowPerFullWindowNamedDcThenBands) {
  const auto m = analyse(std::vector<float>(10 * kWindowSize + 500, 0.0f), paper_preset());
  EXPECT_EQ(m.steps(), 10u);
  ASSERT_EQ(m.channels(), 16u);
  EXPECT_EQ(m.names.front(), "dc");
  EXPECT_EQ(m.names.back(), "band15");
  EXPECT_DOUBLE_EQ(m.step_seconds, 1024.0 / 44100.0);
}

TEST(PulseAnalyzer, ToneInOneBandLightsThatBandAndItsPaperMirror) {
  // Bin 100 lies in paper band 1 (inputs count DC first: input 2) and, mirrored,
  // in band 13 (input 14).
  const auto m = analyse(silence_then(test::bin_tone(100, 20 * kWindowSize), 50), paper_preset());
  EXPECT_EQ(lit_at(m, 50), (std::vector<std::size_t>{2, 14}));
}

TEST(PulseAnalyzer, ToneInOneLogBandLightsOnlyThatBand) {
  // Bin 100 (4.3 kHz) is inside log band 11's bins, away from its edges, so the
  // Hann window's spread of one bin stays inside the band.
  const auto bands = make_bands(BandLayout::log, kWindowSize, kReferenceSampleRate);
  std::size_t band_of_bin = 0;
  for (std::size_t b = 0; b < kBandCount; ++b)
    if (bands.bands[b].bins.front() < 100 && bands.bands[b].bins.back() > 100) band_of_bin = b;
  ASSERT_GT(band_of_bin, 0u);
  const auto m = analyse(silence_then(test::bin_tone(100, 20 * kWindowSize), 50), musical_preset());
  EXPECT_EQ(lit_at(m, 50), (std::vector<std::size_t>{band_of_bin + 1}));
}

TEST(PulseAnalyzer, SilenceGivesZeros) {
  for (const auto& params : {paper_preset(), musical_preset()}) {
    const auto m = analyse(std::vector<float>(200 * kWindowSize, 0.0f), params);
    // f(1) / (1 - g) for the paper (ratio 1 where nothing changes): 0.034; 0 for log flux.
    for (float v : m.values) EXPECT_LT(v, 0.04f) << params.preset;
  }
}

TEST(PulseAnalyzer, ClickTrainPulsesOnEachClickAndRestsBetween) {
  const double bpm = 120;
  const auto x = test::click_train(bpm, 8.0);
  for (const auto& params : {paper_preset(), musical_preset()}) {
    const auto m = analyse(x, params);
    std::size_t clicks = 0;
    for (double t = 0.5; t < 7.9; t += 60.0 / bpm, ++clicks) {
      const auto step = static_cast<std::size_t>(t / m.step_seconds);
      float peak = 0;
      for (std::size_t s = step; s <= step + 1; ++s)
        peak = std::max(peak, *std::max_element(m.row(s).begin(), m.row(s).end()));
      EXPECT_GT(peak, 0.9f) << params.preset << " click at " << t;
      // By 0.1 s before the next click everything has decayed (0.8^17 = 0.02).
      const auto between = static_cast<std::size_t>((t + 60.0 / bpm - 0.1) / m.step_seconds);
      const auto row = m.row(between);
      EXPECT_LT(*std::max_element(row.begin(), row.end()), 0.1f) << params.preset << " after " << t;
    }
    EXPECT_EQ(clicks, 15u);
  }
}

TEST(PulseAnalyzer, DcOffsetAndAClickAtTheVeryStartStayFinite) {
  std::vector<float> x(100 * kWindowSize, 0.25f);  // a DC offset from the first sample
  x[0] = 1.0f;                                     // and a click on it
  for (const auto& params : {paper_preset(), musical_preset()}) {
    const auto m = analyse(x, params);
    for (float v : m.values) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
    }
    // A steady offset is no surprise once it has been heard.
    EXPECT_LT(m.row(60)[0], 0.05f) << params.preset;
  }
}

TEST(PulseAnalyzer, GammaZeroGivesTheRawSigmoid) {
  HearingParams raw = paper_preset();
  raw.gamma = 0;
  PulseAnalyzer analyzer(raw, /*keep_traces=*/true);
  const auto x = test::click_train(100, 4.0);
  analyzer.push(x);
  const auto& t = analyzer.traces();
  ASSERT_EQ(t.sigmoid.size(), analyzer.pulses().values.size());
  for (std::size_t i = 0; i < t.sigmoid.size(); ++i) {
    ASSERT_FLOAT_EQ(analyzer.pulses().values[i], t.sigmoid[i]);
    // And f is the paper's logistic of the ratio.
    ASSERT_NEAR(t.sigmoid[i], 1.0 / (1.0 + std::exp(-(t.ratio[i] - 6.0))), 1e-6);
  }
}

TEST(PulseAnalyzer, DecayFollowsTheRecursion) {
  // After a lone click, the pulse falls by g each step while f stays tiny.
  HearingParams p = paper_preset();
  p.gamma = 0.7;
  PulseAnalyzer analyzer(p, true);
  std::vector<float> x = test::click_train(1, 3.0);  // one click at 0.5 s
  analyzer.push(x);
  const auto& m = analyzer.pulses();
  const auto& f = analyzer.traces().sigmoid;
  for (std::size_t s = 30; s < 60; ++s)
    for (std::size_t c = 0; c < 16; ++c) {
      const double expected = std::min(1.0, f[s * 16 + c] + 0.7 * m.row(s - 1)[c]);
      ASSERT_NEAR(m.row(s)[c], expected, 1e-6);
    }
}

TEST(PulseAnalyzer, RejectsParametersOutOfRange) {
  auto with = [](auto change) {
    HearingParams p = paper_preset();
    change(p);
    return p;
  };
  EXPECT_THROW(PulseAnalyzer(with([](auto& p) { p.gamma = 1.0; })), std::invalid_argument);
  EXPECT_THROW(PulseAnalyzer(with([](auto& p) { p.gamma = -0.1; })), std::invalid_argument);
  EXPECT_THROW(PulseAnalyzer(with([](auto& p) { p.alpha = 0; })), std::invalid_argument);
  EXPECT_THROW(PulseAnalyzer(with([](auto& p) { p.beta = NAN; })), std::invalid_argument);
  EXPECT_THROW(PulseAnalyzer(with([](auto& p) { p.history = 0; })), std::invalid_argument);
  EXPECT_THROW(preset_by_name("loud"), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::audio
