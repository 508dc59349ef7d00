// The beat tracker (audio/beat_tracker.hpp) through the rhythm analyzer, on
// click trains whose beats are known exactly.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "audio/onsets.hpp"
#include "audio/rhythm_analyzer.hpp"
#include "signals.hpp"

namespace dancevo::audio {
namespace {

std::vector<double> click_times(double bpm, double seconds, double first = 0.5) {
  std::vector<double> times;
  for (double t = first; t < seconds; t += 60.0 / bpm) times.push_back(t);
  return times;
}

Rhythm rhythm_of(const std::vector<float>& samples, const BeatTrackerParams& params = {}) {
  RhythmAnalyzer analyzer;
  analyzer.push(samples);
  return analyzer.finish(params);
}

double median_interval(const std::vector<double>& beats) {
  std::vector<double> intervals;
  for (std::size_t i = 1; i < beats.size(); ++i) intervals.push_back(beats[i] - beats[i - 1]);
  std::sort(intervals.begin(), intervals.end());
  return intervals.empty() ? 0.0 : intervals[intervals.size() / 2];
}

// Clicks at 90, 120 and 150 bpm: every click found within 50 ms (two onset
// frames), the period within 2%.
TEST(BeatTracker, FindsTheClicksOfATrainAtItsTempo) {
  for (const double bpm : {90.0, 120.0, 150.0}) {
    const Rhythm rhythm = rhythm_of(test::click_train(bpm, 30.0));
    EXPECT_EQ(rhythm.beat_source, BeatSource::tracked);
    const auto score = score_onsets(rhythm.beats, click_times(bpm, 30.0), 0.05);
    EXPECT_GE(score.f_measure, 0.95) << bpm << " bpm: " << score.matched << " of " << score.truth;
    EXPECT_NEAR(median_interval(rhythm.beats), 60.0 / bpm, 0.02 * 60.0 / bpm) << bpm;
  }
}

// 20 s at 120 bpm, then 20 s at 150: the local tempo follows.
TEST(BeatTracker, FollowsATempoChange) {
  std::vector<float> song = test::click_train(120.0, 20.0);
  const std::vector<float> faster = test::click_train(150.0, 20.0, kReferenceSampleRate, 0.0);
  song.insert(song.end(), faster.begin(), faster.end());
  std::vector<double> truth = click_times(120.0, 20.0);
  for (const double t : click_times(150.0, 20.0, 0.0)) truth.push_back(20.0 + t);
  truth.erase(
      std::unique(truth.begin(), truth.end(), [](double a, double b) { return b - a < 0.2; }),
      truth.end());
  const auto score = score_onsets(rhythm_of(song).beats, truth, 0.05);
  EXPECT_GE(score.f_measure, 0.9) << score.matched << " of " << score.truth;
}

TEST(BeatTracker, GivesNoBeatsForLessThanOneSlowBeatOfSound) {
  EXPECT_TRUE(rhythm_of(test::click_train(120.0, 0.8)).beats.empty());
  EXPECT_EQ(rhythm_of(test::click_train(120.0, 0.8)).beat_source, BeatSource::none);
  EXPECT_TRUE(track_beats({}, kOnsetFrameSeconds).empty());
}

// Digital silence has no onsets; the tracker still returns a steady, sorted grid.
TEST(BeatTracker, KeepsAnIncreasingGridThroughSilence) {
  const Rhythm rhythm = rhythm_of(std::vector<float>(10 * 44100, 0.0f));
  EXPECT_TRUE(std::is_sorted(rhythm.beats.begin(), rhythm.beats.end()));
  EXPECT_TRUE(std::adjacent_find(rhythm.beats.begin(), rhythm.beats.end()) == rhythm.beats.end());
  for (const float level : rhythm.level_db) EXPECT_EQ(level, kSilentLevelDb);
}

TEST(BeatTracker, RefusesParametersOutOfRangeNamingThem) {
  const auto refused = [](BeatTrackerParams p, const char* field) {
    try {
      validate(p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
    }
  };
  BeatTrackerParams p;
  p.min_bpm = 5;
  refused(p, "min_bpm");
  p = {};
  p.max_bpm = 50;
  refused(p, "max_bpm");
  p = {};
  p.window_seconds = 1;
  refused(p, "window_seconds");
  p = {};
  p.tempo_change = 0;
  refused(p, "tempo_change");
  p = {};
  p.tightness = std::nan("");
  refused(p, "tightness");
  EXPECT_THROW(track_beats(std::vector<float>(100, 1.0f), 0.0), std::invalid_argument);
}

TEST(RhythmAnalyzer, MeasuresTheLevelOfEveryStepWindow) {
  // A full-scale sine has a mean square of 1/2: -3.01 dB; one at -20 dB of it, -23.01.
  std::vector<float> song = test::bin_tone(8, 4 * kWindowSize, 1.0);
  const std::vector<float> quiet = test::bin_tone(8, 2 * kWindowSize, 0.1);
  song.insert(song.end(), quiet.begin(), quiet.end());
  song.resize(song.size() + 500);  // a partial window is not a step
  RhythmAnalyzer analyzer;
  analyzer.push(song);
  ASSERT_EQ(analyzer.levels().size(), 6u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(analyzer.levels()[k], -3.0103, 1e-3);
  for (std::size_t k = 4; k < 6; ++k) EXPECT_NEAR(analyzer.levels()[k], -23.0103, 1e-3);
}

TEST(RhythmAnalyzer, GivesTheSameRhythmWhateverTheBlockSize) {
  const std::vector<float> song = test::click_train(128.0, 12.0);
  RhythmAnalyzer whole, pieces;
  whole.push(song);
  for (std::size_t at = 0; at < song.size(); at += 777)
    pieces.push(
        std::span<const float>(song).subspan(at, std::min<std::size_t>(777, song.size() - at)));
  ASSERT_EQ(whole.onset_strength().size(), pieces.onset_strength().size());
  EXPECT_TRUE(std::equal(whole.onset_strength().begin(), whole.onset_strength().end(),
                         pieces.onset_strength().begin()));
  EXPECT_TRUE(std::equal(whole.levels().begin(), whole.levels().end(), pieces.levels().begin()));
  EXPECT_EQ(whole.finish().beats, pieces.finish().beats);
  // One onset frame every half step, for every full window.
  EXPECT_EQ(whole.onset_strength().size(), (song.size() - kWindowSize) / (kWindowSize / 2) + 1);
}

TEST(RhythmAnalyzer, HearsAClickAsAnOnsetInTheFrameThatContainsIt) {
  const std::vector<float> song = test::click_train(60.0, 3.0, kReferenceSampleRate, 1.0);
  RhythmAnalyzer analyzer;
  analyzer.push(song);
  const auto onset = analyzer.onset_strength();
  const auto loudest = static_cast<std::size_t>(
      std::max_element(onset.begin(),
                       onset.begin() + static_cast<std::ptrdiff_t>(onset.size() / 2)) -
      onset.begin());
  // Frame j covers samples [512 j, 512 j + 1024): the click at 1.0 s enters frame 85 or 86.
  EXPECT_NEAR(static_cast<double>(loudest), 1.0 / kOnsetFrameSeconds - 1.0, 1.5);
}

}  // namespace
}  // namespace dancevo::audio
