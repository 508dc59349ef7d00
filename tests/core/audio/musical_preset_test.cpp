// The claim of PULSES.md: on every MIDI render in ../shared/media, the musical
// preset hears the drum hits at least as well as aubio's default onset detector,
// and the paper's settings clearly worse. Runs aubioonset when it is installed
// (the README's test command installs it) and skips where the media are absent.
#include <gtest/gtest.h>

#include <filesystem>

#include "audio/onsets.hpp"
#include "audio/song_analysis.hpp"
#include "cli/subprocess.hpp"

namespace dancevo::audio {
namespace {

const std::filesystem::path kMedia = DANCEVO_SHARED_MEDIA;

class MusicalPreset : public ::testing::TestWithParam<const char*> {};

TEST_P(MusicalPreset, HearsTheSharedRendersAtLeastAsWellAsAubio) {
  const auto song = kMedia / (std::string(GetParam()) + ".render.flac");
  const auto truth_csv = kMedia / (std::string(GetParam()) + ".truth.csv");
  if (!std::filesystem::exists(song)) GTEST_SKIP() << "no shared media at " << kMedia;
  if (!cli::on_path("aubioonset")) GTEST_SKIP() << "aubioonset is not installed";
  const auto truth = read_truth_times(truth_csv, "drum");
  const auto printed = cli::run_and_capture({"aubioonset", "-i", song.string()});
  ASSERT_TRUE(printed.has_value());
  const double aubio = score_onsets(parse_onset_lines(*printed), truth).f_measure;
  const double musical =
      score_onsets(pick_onsets(analyze_audio_file(song, musical_preset()).pulses), truth).f_measure;
  const double paper =
      score_onsets(pick_onsets(analyze_audio_file(song, paper_preset()).pulses), truth).f_measure;
  RecordProperty("aubio_f", std::to_string(aubio));
  RecordProperty("musical_f", std::to_string(musical));
  EXPECT_GE(musical, aubio) << "paper " << paper;
  EXPECT_LT(paper, 0.65);
  EXPECT_GT(musical, paper + 0.2);
}

INSTANTIATE_TEST_SUITE_P(Renders, MusicalPreset,
                         ::testing::Values("midnight_snow_run", "ttsong_iii_imuh3"));

}  // namespace
}  // namespace dancevo::audio
