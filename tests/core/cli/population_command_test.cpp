// dancevo population / dancer / dance, as a pipeline drives them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command_fixture.hpp"
#include "formats/dancer_file.hpp"
#include "formats/input_kinds.hpp"
#include "neat/population.hpp"

namespace dancevo::cli {
namespace {

class PopulationCommand : public CommandTest {
 protected:
  nlohmann::json show(const std::string& file) {
    const auto run = dancevo({"population", "show", file, "--json"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output);
  }
  // The run failed (exit code 1) and said `message`.
  static void expect_error(const ProcessResult& run, const std::string& message) {
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << run.output;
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

// The columns of a `dancevo dance` CSV, one vector of cells per column.
std::vector<std::vector<std::string>> csv_columns(const std::string& text) {
  std::vector<std::vector<std::string>> columns;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; std::getline(cells, cell, ','); ++c) {
      if (columns.size() <= c) columns.emplace_back();
      columns[c].push_back(cell);
    }
  }
  return columns;
}

TEST_F(PopulationCommand, APartsMutationChangesOnlyThoseParts) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "5", "-o", path("pop.json")}).exit_code, 0);
  const auto run = dancevo({"population", "mutate", path("pop.json"), "--pick", "2", "--parts",
                            "arms", "--power", "1", "-o", path("next.json")});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("by mutating dancer 2 (arms)"), std::string::npos) << run.output;
  // The lineage says what each generation changed.
  const auto lineage = show(path("next.json"))["lineage"];
  ASSERT_EQ(lineage.size(), 2u);
  EXPECT_EQ(lineage[1]["breeding"], "mutation");
  EXPECT_EQ(lineage[1]["parts"], "arms");
  EXPECT_EQ(lineage[1]["pick"], 2);
  EXPECT_EQ(lineage[0]["children"], nlohmann::json::array({1}));
  EXPECT_FALSE(lineage[0].contains("parts"));
  std::vector<std::vector<std::vector<std::string>>> dances;
  for (const char* pick : {"2", "4"}) {
    ASSERT_EQ(
        dancevo({"dancer", "extract", path("next.json"), "--pick", pick, "-o", path("d.json")})
            .exit_code,
        0);
    ASSERT_EQ(dancevo({"dance", path("d.json"), (kSamples / "demo_dnb.wav").string(), "--csv",
                       path("d.csv")})
                  .exit_code,
              0);
    dances.push_back(csv_columns(read(path("d.csv"))));
  }
  ASSERT_EQ(dances[0].size(), 35u);  // time and 34 channels
  for (std::size_t c = 1; c < dances[0].size(); ++c) {
    const std::string& name = dances[0][c][0];
    const bool arm =
        name.find("arm") != std::string::npos || name.find("hand") != std::string::npos;
    if (arm)
      EXPECT_NE(dances[0][c], dances[1][c]) << name;
    else
      EXPECT_EQ(dances[0][c], dances[1][c]) << name;
  }
  const auto wrong = dancevo({"population", "mutate", path("pop.json"), "--pick", "2", "--parts",
                              "wings", "-o", path("next.json")});
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("unknown body part 'wings'"), std::string::npos) << wrong.output;
}

TEST_F(PopulationCommand, AGraftGivesTheOthersThePickedDancersParts) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "6", "-o", path("pop.json")}).exit_code, 0);
  const auto run = dancevo({"population", "graft", path("pop.json"), "--pick", "3", "--parts",
                            "legs", "-o", path("next.json")});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("by grafting dancer 3's legs"), std::string::npos) << run.output;
  EXPECT_EQ(nlohmann::json::parse(read(path("next.json")))["generations"][1]["breeding"], "graft");
  std::vector<std::vector<std::vector<std::string>>> dances;
  for (const auto& [file, pick] :
       {std::pair{"pop.json", "1"}, std::pair{"pop.json", "3"}, std::pair{"next.json", "1"}}) {
    ASSERT_EQ(
        dancevo({"dancer", "extract", path(file), "--pick", pick, "-o", path("d.json")}).exit_code,
        0);
    ASSERT_EQ(dancevo({"dance", path("d.json"), (kSamples / "demo_dnb.wav").string(), "--csv",
                       path("d.csv")})
                  .exit_code,
              0);
    dances.push_back(csv_columns(read(path("d.csv"))));
  }
  for (std::size_t c = 1; c < dances[2].size(); ++c) {
    const std::string& name = dances[2][c][0];
    const bool leg = name.find("thigh") != std::string::npos ||
                     name.find("shin") != std::string::npos ||
                     name.find("foot") != std::string::npos;
    EXPECT_EQ(dances[2][c], dances[leg ? 1 : 0][c]) << name;
  }
  EXPECT_NE(
      dancevo({"population", "graft", path("pop.json"), "--pick", "3", "-o", path("next.json")})
          .exit_code,
      0);  // --parts is required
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

// A valid dancer file for another body: 16 inputs and 20 outputs, driving a
// channel map that is not the humanoid.
void write_other_body_dancer(const std::string& path) {
  const auto population = neat::Population::random(InputKind::audio, {16, 20}, 5);
  formats::DancerFile dancer = formats::extract_dancer(population, 0, "Quadruped");
  dancer.channel_map = "quadruped-20";
  formats::write_dancer_file(path, dancer);
}

// The command line checks founders as the add-on does: a founder for another
// body gets its file's name and both shapes, and nothing is written.
TEST_F(PopulationCommand, AWrongShapeFounderIsNamedWithBothShapes) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "1", "-o", path("pop.json")}).exit_code, 0);
  ASSERT_EQ(dancevo({"dancer", "extract", path("pop.json"), "--pick", "1", "-o", path("a.json")})
                .exit_code,
            0);
  write_other_body_dancer(path("quad.json"));
  std::ofstream(path("out.json")) << "keep me";
  const auto alone = dancevo(
      {"population", "new", "--seed", "2", "--from", path("quad.json"), "-o", path("out.json")});
  expect_error(alone, path("quad.json") +
                          ": this dancer has 16 inputs and 20 outputs, but audio dancers have "
                          "16 and 34 (it was made for another body or another kind of song)");
  const auto second = dancevo({"population", "new", "--seed", "2", "--from", path("a.json"),
                               "--from", path("quad.json"), "-o", path("out.json")});
  expect_error(second, path("quad.json") +
                           ": this dancer has 16 inputs and 20 outputs, but dancer 1 (" +
                           path("a.json") + ") has 16 and 34");
  EXPECT_EQ(second.output.find("dancer 0"), std::string::npos) << second.output;
  EXPECT_EQ(read(path("out.json")), "keep me");
  // Dancing it is refused the same way.
  const auto danced = dancevo({"dance", path("quad.json"), (kSamples / "demo_dnb.wav").string(),
                               "--csv", path("out.json")});
  expect_error(danced, path("quad.json") + ": this dancer has 16 inputs and 20 outputs");
  EXPECT_EQ(read(path("out.json")), "keep me");
}

TEST_F(PopulationCommand, FoundersOfAnotherKindOrTooManyAreRefused) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "1", "-o", path("audio.json")}).exit_code, 0);
  ASSERT_EQ(dancevo({"population", "new", "--seed", "1", "--kind", "midi", "-o", path("midi.json")})
                .exit_code,
            0);
  for (const char* population : {"audio", "midi"}) {
    ASSERT_EQ(
        dancevo({"dancer", "extract", path((std::string(population) + ".json").c_str()), "--pick",
                 "1", "-o", path((std::string(population) + "_dancer.json").c_str())})
            .exit_code,
        0);
  }
  const auto mixed =
      dancevo({"population", "new", "--seed", "3", "--from", path("audio_dancer.json"), "--from",
               path("midi_dancer.json"), "-o", path("out.json")});
  expect_error(mixed, path("midi_dancer.json") + ": this dancer hears midi songs, but dancer 1 (" +
                          path("audio_dancer.json") + ") hears audio songs");
  std::vector<std::string> six{"population", "new", "--seed", "3"};
  for (int i = 0; i < 6; ++i) {
    six.push_back("--from");
    six.push_back(path("audio_dancer.json"));
  }
  six.push_back("-o");
  six.push_back(path("out.json"));
  const auto too_many = dancevo(six);
  expect_error(too_many, "a population starts from 1 to 5 dancers, not 6");
  const auto unknown =
      dancevo({"population", "new", "--seed", "3", "--kind", "polka", "-o", path("out.json")});
  expect_error(unknown, "unknown --kind 'polka' (choose audio or midi)");
  EXPECT_FALSE(std::filesystem::exists(path("out.json")));
}

TEST_F(PopulationCommand, MutateOnASongShowsTheMostDifferentOfManyAndPlainDoesNot) {
  const std::string song = (kSamples / "demo_dnb.mid").string();
  ASSERT_EQ(dancevo({"population", "new", "--seed", "5", "--kind", "midi", "-o", path("p.json")})
                .exit_code,
            0);
  const auto chosen = dancevo({"population", "mutate", path("p.json"), "--pick", "1", "--song",
                               song, "-o", path("chosen.json")});
  ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
  EXPECT_NE(chosen.output.find("the four most different of 24"), std::string::npos);
  const auto plain = dancevo({"population", "mutate", path("p.json"), "--pick", "1", "--song", song,
                              "--plain", "-o", path("plain.json")});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("plain mutants"), std::string::npos);
  ASSERT_EQ(
      dancevo({"population", "mutate", path("p.json"), "--pick", "1", "-o", path("bare.json")})
          .exit_code,
      0);
  EXPECT_EQ(show(path("plain.json")), show(path("bare.json")));
  EXPECT_EQ(read(path("plain.json")), read(path("bare.json")));
  EXPECT_NE(read(path("chosen.json")), read(path("plain.json")));
  // The kept dancer is the same in both.
  EXPECT_EQ(show(path("chosen.json"))["dancers"][0], show(path("plain.json"))["dancers"][0]);

  // An audio population and a MIDI song: the population file is named.
  ASSERT_EQ(dancevo({"population", "new", "--seed", "5", "-o", path("a.json")}).exit_code, 0);
  expect_error(dancevo({"population", "mutate", path("a.json"), "--pick", "1", "--song", song, "-o",
                        path("out.json")}),
               "a.json: these dancers hear audio songs, but");
  EXPECT_FALSE(std::filesystem::exists(path("out.json")));
}

}  // namespace
}  // namespace dancevo::cli
