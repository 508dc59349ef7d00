#include "audio/onsets.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.hpp"

namespace dancevo::audio {
namespace {

TEST(ScoreOnsets, CountsOneToOneMatchesWithinTheTolerance) {
  // 0.50 matches 0.52; 1.00 has two candidates but matches once; 2.0 is missed.
  const auto s = score_onsets({0.52, 0.98, 1.01, 3.0}, {0.50, 1.00, 2.00}, 0.05);
  EXPECT_EQ(s.matched, 2u);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 3);
  EXPECT_NEAR(s.f_measure, 2 * 0.5 * (2.0 / 3) / (0.5 + 2.0 / 3), 1e-12);
  EXPECT_EQ(score_onsets({}, {1.0}).f_measure, 0.0);
  EXPECT_EQ(score_onsets({1.06}, {1.0}, 0.05).matched, 0u);
}

TEST(PickOnsets, FindsEachRisingEdgeOnce) {
  InputMatrix m;
  m.names.assign(16, "x");
  m.step_seconds = 0.01;
  const std::size_t steps = 100;
  m.values.assign(steps * 16, 0.0f);
  for (std::size_t hit : {10u, 40u, 70u})  // a pulse in the top band, decaying
    for (std::size_t s = hit; s < hit + 10; ++s)
      m.values[s * 16 + 15] = 1.0f - 0.1f * static_cast<float>(s - hit);
  const auto onsets = pick_onsets(m);
  ASSERT_EQ(onsets.size(), 3u);
  EXPECT_DOUBLE_EQ(onsets[0], 0.10);
  EXPECT_DOUBLE_EQ(onsets[2], 0.70);
  // The DC input weighs nothing: a pulse there alone is no onset.
  for (auto& v : m.values) v = 0;
  m.values[50 * 16] = 1.0f;
  EXPECT_TRUE(pick_onsets(m).empty());
}

TEST(TruthCsv, ReadsOneKindMergingSimultaneousHits) {
  const auto path = std::filesystem::temp_directory_path() / "dancevo_truth_test.csv";
  std::ofstream(path) << "time_s,tick,kind,value\n0.5,0,drum,36:100\n0.51,0,drum,42:90\n"
                         "0.5,0,beat,1\n1.0,480,drum,38:80\n";
  EXPECT_EQ(read_truth_times(path, "drum"), (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(read_truth_times(path, "beat"), (std::vector<double>{0.5}));
  try {
    read_truth_times(path, "kick");
    ADD_FAILURE() << "a truth without kick rows was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.problem(), "has no \"kick\" rows");
  }
  std::ofstream(path) << "time_s,tick,kind,value\nsoon,0,drum,36:100\n";
  EXPECT_THROW(read_truth_times(path, "drum"), InputError);
  std::ofstream(path) << "a,b\n";
  EXPECT_THROW(read_truth_times(path, "drum"), InputError);
  std::filesystem::remove(path);
}

TEST(AubioOutput, KeepsTheNumbers) {
  EXPECT_EQ(parse_onset_lines("0.5\n\nbanner\n0.25\n"), (std::vector<double>{0.25, 0.5}));
}

}  // namespace
}  // namespace dancevo::audio
