// The dancevo command as a pipeline sees it: the files it writes, its exit
// code and its messages, run as a separate process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "command_fixture.hpp"

namespace dancevo::cli {
namespace {

const std::filesystem::path kData = kTestData;

class DancevoCommand : public CommandTest {};

TEST_F(DancevoCommand, PulsesCsvHasANamedHeaderAndOneRowPerStep) {
  const auto csv = dir_ / "pulses.csv";
  const auto run = dancevo({"pulses", (kSamples / "demo_dnb.wav").string(), "--csv", csv.string(),
                            "--from", "1", "--to", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream lines(read(csv));
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("time,dc,band01,band02,", 0), 0u) << header;
  EXPECT_NE(header.find(",band15"), std::string::npos);
  std::size_t rows = 0;
  std::string row, first;
  while (std::getline(lines, row)) {
    if (rows++ == 0) first = row;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 16);
  }
  // Steps 43 (1.0 s) to 86 (2.0 s), the first stamped with its own time.
  EXPECT_EQ(rows, 43u);
  EXPECT_EQ(first.rfind("0.998458,", 0), 0u) << first;
}

TEST_F(DancevoCommand, PulsesPngIsAPicture) {
  const auto png = dir_ / "figure.png";
  const auto run = dancevo({"pulses", (kSamples / "demo_dnb.wav").string(), "--png", png.string(),
                            "--preset", "paper", "--gamma", "0"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read(png).substr(1, 3), "PNG");
  EXPECT_NE(run.output.find("preset paper"), std::string::npos) << run.output;
}

TEST_F(DancevoCommand, MidiSongsGiveFourInputs) {
  const auto csv = dir_ / "midi.csv";
  const auto run = dancevo({"pulses", (kSamples / "demo_dnb.mid").string(), "--csv", csv.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream lines(read(csv));
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header, "time,beat,measure,song,drums");
}

TEST_F(DancevoCommand, ABadSongFailsClearlyAndLeavesTheOutputAlone) {
  const auto csv = dir_ / "kept.csv";
  std::ofstream(csv) << "precious\n";
  const auto song = kData / "codec" / "random.mp3";
  const auto run = dancevo({"pulses", song.string(), "--csv", csv.string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("dancevo: error: " + song.string() + ": is not a WAV"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(read(csv), "precious\n");
  // No temporary file is left beside it either.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1);
}

TEST_F(DancevoCommand, WrongOptionsAreRefused) {
  const auto song = (kSamples / "demo_dnb.wav").string();
  EXPECT_NE(
      dancevo({"pulses", song, "--preset", "loud"}).output.find("unknown hearing preset 'loud'"),
      std::string::npos);
  EXPECT_EQ(dancevo({"pulses", song, "--gamma", "1.5"}).exit_code, 1);
  EXPECT_EQ(dancevo({"pulses", song, "--from", "5", "--to", "2"}).exit_code, 1);
  EXPECT_NE(dancevo({"pulses"}).exit_code, 0);
  EXPECT_NE(dancevo({"dance-badly"}).exit_code, 0);
}

TEST_F(DancevoCommand, EvalOnsetsPrintsTheScores) {
  const auto run = dancevo({"eval-onsets", (kSamples / "demo_dnb.wav").string(),
                            (kSamples / "demo_dnb.truth.csv").string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("dancevo (musical)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("F-measure"), std::string::npos);
}

}  // namespace
}  // namespace dancevo::cli
