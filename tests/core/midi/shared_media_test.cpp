// Known answers: the shared media's truth CSVs list the exact beat, bar and
// kick times (kick values are "key:velocity") of two real MIDI files, computed by another program.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "midi/drum_hits.hpp"
#include "midi/metre_grid.hpp"
#include "midi/midi_features.hpp"
#include "midi/smf_reader.hpp"

namespace dancevo::midi {
namespace {

const std::filesystem::path kMedia = DANCEVO_SHARED_MEDIA;

struct TruthRow {
  double seconds = 0.0;
  std::uint64_t tick = 0;
  std::string value;
};

// The rows of one kind from NAME.truth.csv (columns time_s,tick,kind,value).
std::vector<TruthRow> truth_rows(const std::filesystem::path& csv, const std::string& kind) {
  std::ifstream in(csv);
  std::vector<TruthRow> rows;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string seconds, tick, row_kind, value;
    std::getline(fields, seconds, ',');
    std::getline(fields, tick, ',');
    std::getline(fields, row_kind, ',');
    std::getline(fields, value);
    if (row_kind == kind) rows.push_back(TruthRow{std::stod(seconds), std::stoull(tick), value});
  }
  return rows;
}

class SharedMidi : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    midi_ = kMedia / (GetParam() + ".mid");
    truth_ = kMedia / (GetParam() + ".truth.csv");
    if (!std::filesystem::exists(midi_) || !std::filesystem::exists(truth_)) {
      GTEST_SKIP() << "shared media not found: " << midi_;
    }
    song_ = read_smf(midi_);
  }

  std::filesystem::path midi_, truth_;
  MidiFile song_;
};

constexpr double kTolerance = 0.001;  // 1 ms

TEST_P(SharedMidi, BeatTimesMatchTheTruth) {
  const auto truth = truth_rows(truth_, "beat");
  const auto beats = beat_times(song_);
  ASSERT_GT(truth.size(), 100u);
  ASSERT_EQ(beats.size(), truth.size());
  for (std::size_t i = 0; i < beats.size(); ++i) {
    ASSERT_NEAR(beats[i].seconds, truth[i].seconds, kTolerance) << "beat " << i;
    ASSERT_DOUBLE_EQ(beats[i].tick, static_cast<double>(truth[i].tick)) << "beat " << i;
    ASSERT_EQ(std::to_string(beats[i].index), truth[i].value);
  }
}

TEST_P(SharedMidi, BarTimesMatchTheTruth) {
  const auto truth = truth_rows(truth_, "bar");
  const auto bars = bar_times(song_);
  ASSERT_GT(truth.size(), 30u);
  ASSERT_EQ(bars.size(), truth.size());
  for (std::size_t i = 0; i < bars.size(); ++i) {
    ASSERT_NEAR(bars[i].seconds, truth[i].seconds, kTolerance) << "bar " << i;
    ASSERT_EQ(std::to_string(bars[i].number), truth[i].value);
  }
}

TEST_P(SharedMidi, TimeSignatureBeatsMatchTheTruth) {
  const auto truth = truth_rows(truth_, "tsbeat");
  const auto beats = metre_beat_times(song_);
  ASSERT_EQ(beats.size(), truth.size());
  for (std::size_t i = 0; i < beats.size(); ++i) {
    ASSERT_NEAR(beats[i].seconds, truth[i].seconds, kTolerance) << "beat " << i;
    ASSERT_EQ(std::to_string(beats[i].beat_in_bar), truth[i].value) << "beat " << i;
  }
}

TEST_P(SharedMidi, KickTimesMatchTheTruth) {
  const auto truth = truth_rows(truth_, "kick");
  const auto kicks = kick_onsets(song_);
  ASSERT_GT(truth.size(), 100u);
  ASSERT_EQ(kicks.size(), truth.size());
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    ASSERT_NEAR(kicks[i].seconds, truth[i].seconds, kTolerance) << "kick " << i;
    ASSERT_EQ(std::to_string(kicks[i].key) + ":" + std::to_string(kicks[i].velocity),
              truth[i].value)
        << "kick " << i;
  }
}

TEST_P(SharedMidi, EndAndNoteCountsMatchTheTruth) {
  const auto end = truth_rows(truth_, "end");
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(song_.end_tick, end[0].tick);
  EXPECT_NEAR(song_.end_seconds, end[0].seconds, kTolerance);
  EXPECT_EQ(song_.notes.size(), truth_rows(truth_, "note").size());
  std::vector<std::uint8_t> every_key(128);
  std::iota(every_key.begin(), every_key.end(), std::uint8_t{0});
  EXPECT_EQ(note_onsets(song_, kDrumChannel, every_key).size(), truth_rows(truth_, "drum").size());
}

TEST_P(SharedMidi, FeaturesCoverTheSongAndPeakOnKicks) {
  const InputMatrix m = midi_features(song_);
  EXPECT_EQ(m.steps(), static_cast<std::size_t>(std::ceil(song_.end_seconds / kStepSeconds)));
  for (const float v : m.values) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
  // Every kick's step holds at least that kick's velocity.
  for (const auto& kick : truth_rows(truth_, "kick")) {
    const auto step = static_cast<std::size_t>(kick.seconds / kStepSeconds);
    ASSERT_GE(m.row(step)[3] + 1e-3f,
              std::stof(kick.value.substr(kick.value.find(':') + 1)) / 127.0f)
        << kick.seconds;
  }
}

INSTANTIATE_TEST_SUITE_P(Truth, SharedMidi,
                         ::testing::Values("ttsong_iii_imuh3", "midnight_snow_run"));

}  // namespace
}  // namespace dancevo::midi
