// dancevo population / dancer / dance, as a pipeline drives them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command_fixture.hpp"

namespace dancevo::cli {
namespace {

class PopulationCommand : public CommandTest {
 protected:
  nlohmann::json show(const std::string& file) {
    const auto run = dancevo({"population", "show", file, "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output);
  }
};

TEST_F(PopulationCommand, BreedsAndShowsTheCurrentGeneration) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "7", "-o", path("pop.json")}).exit_code, 0);
  auto shown = show(path("pop.json"));
  EXPECT_EQ(shown["generation"], 0);
  EXPECT_EQ(shown["dancers"][0]["nodes"], 51);
  EXPECT_EQ(shown["dancers"][0]["connections"], 578);
  ASSERT_EQ(dancevo({"population", "mutate", path("pop.json"), "--pick", "2", "--power", "0.7",
                     "-o", path("pop.json")})
                .exit_code,
            0);
  shown = show(path("pop.json"));
  EXPECT_EQ(shown["generation"], 1);
  // Mutants name the picked dancer (2 as the user counts) as their parent.
  EXPECT_EQ(shown["dancers"][0]["parents"][0]["dancer"], 2);
  ASSERT_EQ(
      dancevo({"population", "crossover", path("pop.json"), "--pick", "4", "-o", path("x.json")})
          .exit_code,
      0);
  shown = show(path("x.json"));
  EXPECT_EQ(shown["dancers"][0]["parents"].size(), 2u);
  EXPECT_EQ(shown["generations"], 3);
}

TEST_F(PopulationCommand, TheSameSeedAndPicksGiveTheSameFile) {
  for (const char* name : {"a.json", "b.json"}) {
    ASSERT_EQ(dancevo({"population", "new", "--seed", "42", "-o", path(name)}).exit_code, 0);
    ASSERT_EQ(
        dancevo({"population", "mutate", path(name), "--pick", "3", "-o", path(name)}).exit_code,
        0);
    ASSERT_EQ(
        dancevo({"population", "crossover", path(name), "--pick", "1", "-o", path(name)}).exit_code,
        0);
  }
  EXPECT_EQ(read(path("a.json")), read(path("b.json")));
  ASSERT_EQ(dancevo({"population", "new", "--seed", "43", "-o", path("c.json")}).exit_code, 0);
  EXPECT_NE(read(path("a.json")).substr(0, 4000), read(path("c.json")).substr(0, 4000));
}

TEST_F(PopulationCommand, ExtractedDancersDanceAndFoundNewPopulations) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "3", "-o", path("pop.json")}).exit_code, 0);
  ASSERT_EQ(dancevo({"dancer", "extract", path("pop.json"), "--pick", "5", "--name", "Lola", "-o",
                     path("lola.json")})
                .exit_code,
            0);
  EXPECT_NE(read(path("lola.json")).find("\"Lola\""), std::string::npos);
  const auto run = dancevo({"dance", path("lola.json"), (kSamples / "demo_dnb.wav").string(),
                            "--fps", "24", "--csv", path("dance.csv")});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream lines(read(path("dance.csv")));
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("time,hips.pitch,", 0), 0u) << header;
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 34);
  std::size_t rows = 0;
  while (std::getline(lines, row)) ++rows;
  EXPECT_EQ(rows, 265u);  // 11.03 s at 24 fps, frame 0 included
  ASSERT_EQ(dancevo({"population", "new", "--seed", "9", "--from", path("lola.json"), "-o",
                     path("next.json")})
                .exit_code,
            0);
  EXPECT_EQ(show(path("next.json"))["kind"], "audio");
}

TEST_F(PopulationCommand, ErrorsGoToStderrAndLeaveTheOutputUntouched) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "1", "-o", path("pop.json")}).exit_code, 0);
  std::ofstream(path("out.json")) << "keep me";
  EXPECT_NE(
      dancevo({"population", "mutate", path("pop.json"), "--pick", "6", "-o", path("out.json")})
          .exit_code,
      0);
  EXPECT_NE(
      dancevo({"population", "mutate", path("pop.json"), "--pick", "0", "-o", path("out.json")})
          .exit_code,
      0);
  std::ofstream(path("broken.json"))
      << "{\"format\": \"dance-evolution/population\", \"version\": 1";
  const auto broken = dancevo(
      {"population", "crossover", path("broken.json"), "--pick", "1", "-o", path("out.json")});
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.output.find(path("broken.json")), std::string::npos) << broken.output;
  EXPECT_EQ(read(path("out.json")), "keep me");
  // A dancer bred on audio refuses a MIDI song, naming both.
  ASSERT_EQ(dancevo({"dancer", "extract", path("pop.json"), "--pick", "1", "-o", path("d.json")})
                .exit_code,
            0);
  const auto midi = dancevo(
      {"dance", path("d.json"), (kSamples / "demo_dnb.mid").string(), "--csv", path("out.json")});
  EXPECT_EQ(midi.exit_code, 1);
  EXPECT_NE(midi.output.find("hears audio songs"), std::string::npos) << midi.output;
  EXPECT_EQ(read(path("out.json")), "keep me");
}

}  // namespace
}  // namespace dancevo::cli
