// Analysing samples with the options the measurements use: the rhythm beside
// the pulses, and digital silence spliced in.
#include <stdexcept>

#include <gtest/gtest.h>

#include "audio/song_analysis.hpp"
#include "signals.hpp"

namespace dancevo::audio {
namespace {

TEST(SongAnalysis, SplicesDigitalSilenceWhereAsked) {
  const std::vector<float> tone = test::bin_tone(20, 2 * 44100, 0.5);
  AudioAnalysisOptions options;
  options.silence = SilenceSplice{0.5, 1.5};
  const auto spliced = analyze_samples(tone, musical_preset(), options);
  const auto plain = analyze_samples(tone, musical_preset());
  EXPECT_EQ(spliced.pulses.steps(), static_cast<std::size_t>(3.5 * 44100) / kWindowSize);
  EXPECT_EQ(plain.pulses.steps(), static_cast<std::size_t>(2.0 * 44100) / kWindowSize);
  ASSERT_EQ(spliced.rhythm.steps(), spliced.pulses.steps());
  for (std::size_t k = 0; k < spliced.rhythm.steps(); ++k) {
    const double start = static_cast<double>(k) * kStepSeconds;
    if (start >= 0.5 && start + kStepSeconds <= 2.0) {
      EXPECT_EQ(spliced.rhythm.level_db[k], kSilentLevelDb) << k;
    }
    if (start + kStepSeconds <= 0.5 || start >= 2.0) {
      EXPECT_NEAR(spliced.rhythm.level_db[k], -9.03, 0.01) << k;  // a sine of amplitude 0.5
    }
  }
  // A splice past the end goes at the end.
  options.silence = SilenceSplice{10.0, 1.0};
  EXPECT_EQ(analyze_samples(tone, musical_preset(), options).pulses.steps(),
            static_cast<std::size_t>(3.0 * 44100) / kWindowSize);
}

TEST(SongAnalysis, LeavesTheRhythmOutWhenNotAskedAndRefusesBadSplices) {
  AudioAnalysisOptions options;
  options.rhythm = false;
  EXPECT_EQ(analyze_samples(test::bin_tone(3, 44100), paper_preset(), options).rhythm.steps(), 0u);
  options.silence = SilenceSplice{-1.0, 2.0};
  EXPECT_THROW(analyze_samples(test::bin_tone(3, 44100), paper_preset(), options),
               std::invalid_argument);
  options.silence = SilenceSplice{1.0, 1e9};
  EXPECT_THROW(analyze_samples(test::bin_tone(3, 44100), paper_preset(), options),
               std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::audio
