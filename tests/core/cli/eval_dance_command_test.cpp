// dancevo eval-dance and dancevo beats, run as a separate process on the demo
// loop: the figures of issue 11 as anyone can check them, and their bad inputs.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "command_fixture.hpp"

namespace dancevo::cli {
namespace {

class EvalDanceCommand : public CommandTest {
 protected:
  void SetUp() override {
    CommandTest::SetUp();
    population_ = path("population.json");
    const auto made = dancevo({"population", "new", "--seed", "2024", "-o", population_});
    ASSERT_EQ(made.exit_code, 0) << made.output;
  }
  // The figures of every dancer with 4 s of silence spliced in at 3 s.
  nlohmann::json figures(const std::string& motion) {
    const auto run = dancevo({"eval-dance", population_, song_, "--truth", truth_, "--motion",
                              motion, "--silence-at", "3", "--silence-seconds", "4", "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output);
  }

  std::string population_;
  const std::string song_ = (kSamples / "demo_dnb.wav").string();
  const std::string truth_ = (kSamples / "demo_dnb.truth.csv").string();
};

TEST_F(EvalDanceCommand, MusicalDancersStillInSilenceAndPaperDancersDoNot) {
  const auto musical = figures("musical");
  const auto paper = figures("paper");
  EXPECT_EQ(musical["beat_source"], "truth");
  EXPECT_EQ(musical["beats"], 32);  // 174 bpm over 11 s, moved past the silence
  ASSERT_EQ(musical["dancers"].size(), 5u);
  ASSERT_EQ(paper["dancers"].size(), 5u);
  for (std::size_t d = 0; d < 5; ++d) {
    const auto& m = musical["dancers"][d];
    const auto& p = paper["dancers"][d];
    // The same dancers: only the motion model differs.
    EXPECT_EQ(m["dancer"], p["dancer"]);
    EXPECT_LT(m["silence_ratio"].get<double>(), 0.15) << m;
    EXPECT_GT(p["silence_ratio"].get<double>(), 0.5) << p;
    EXPECT_GT(m["loudness_r"].get<double>(), p["loudness_r"].get<double>()) << m << p;
    EXPECT_GT(m["beat_modulation"].get<double>(), m["beat_control"].get<double>()) << m;
    EXPECT_EQ(m["beat_profile"].size(), 8u);
    // A paper joint cycles at ~210 deg/s whatever it hears.
    EXPECT_GT(p["mean_speed"].get<double>(), 1.5 * m["mean_speed"].get<double>());
  }
  EXPECT_GT(musical["variety"].get<double>(), 10.0);
}

TEST_F(EvalDanceCommand, TheTableNamesTheModelTheBeatsAndEveryDancer) {
  const auto run = dancevo({"eval-dance", population_, song_});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("motion musical"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(tracker)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("dancer 5"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("variety"), std::string::npos) << run.output;
}

TEST_F(EvalDanceCommand, ATruthWithoutBeatsOrAMissingOneNamesTheFile) {
  const auto no_beats = path("kicks.csv");
  std::ofstream(no_beats) << "time_s,tick,kind,value\n1.0,0,kick,100\n";
  auto run = dancevo({"eval-dance", population_, song_, "--truth", no_beats});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find(no_beats + ": has no \"beat\" rows"), std::string::npos) << run.output;
  run = dancevo({"eval-dance", population_, song_, "--truth", path("absent.csv")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("absent.csv: cannot be opened"), std::string::npos) << run.output;
}

TEST_F(EvalDanceCommand, AMidiSongForAudioDancersAndAnUnknownModelAreRefused) {
  auto run = dancevo({"eval-dance", population_, (kSamples / "demo_dnb.mid").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("these dancers hear audio songs"), std::string::npos) << run.output;
  run = dancevo({"eval-dance", population_, song_, "--motion", "robot"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("robot"), std::string::npos) << run.output;
}

TEST_F(EvalDanceCommand, BeatsOfAMidiSongAreItsGridAndOfAudioTheTrackers) {
  auto run = dancevo({"beats", (kSamples / "demo_dnb.mid").string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("32 beats (the MIDI grid), median 174.0 bpm"), std::string::npos)
      << run.output;
  const auto csv = path("beats.csv");
  run = dancevo({"beats", song_, "--csv", csv});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string rows = read(csv);
  EXPECT_EQ(rows.rfind("beat,time_s\n0,", 0), 0u) << rows;
  EXPECT_NE(run.output.find("(tracked)"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace dancevo::cli
