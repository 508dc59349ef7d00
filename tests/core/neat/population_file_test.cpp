#include "neat/population_file.hpp"

#include <bit>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace dancevo::neat {
namespace {

using nlohmann::json;

PopulationFile sample(std::uint64_t seed = 31) {
  // MIDI dancers keep the files small and the tests quick.
  Population population = Population::random(InputKind::midi, {4, 34}, seed);
  for (int i = 0; i < 10; ++i) {
    population.mutate(static_cast<std::size_t>((i * 3) % 5));
    if (i % 4 == 3) population.crossover(static_cast<std::size_t>(i % 5));
  }
  population.go_to(4);
  population.mutate(2, 0.25);
  return PopulationFile{population, "humanoid-34", json{{"preset", "musical"}},
                        json{{"path", "/songs/a.mp3"}, {"bpm", 121.5}}};
}

TEST(PopulationFile, RoundTripIsExactAndBreedingContinuesIdentically) {
  const PopulationFile original = sample();
  PopulationFile back = parse_population(format_population(original));
  EXPECT_TRUE(back.population == original.population);
  EXPECT_EQ(back.population.current_index(), original.population.current_index());
  EXPECT_EQ(back.hearing, original.hearing);
  EXPECT_EQ(back.song, original.song);
  EXPECT_EQ(back.channel_map, "humanoid-34");
  // Bit-exact weights everywhere.
  const auto& a = original.population.generations();
  const auto& b = back.population.generations();
  for (std::size_t g = 0; g < a.size(); ++g) {
    for (std::size_t s = 0; s < kPopulationSize; ++s) {
      const auto& x = a[g].dancers[s].genome.connections;
      const auto& y = b[g].dancers[s].genome.connections;
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(x[i].weight),
                  std::bit_cast<std::uint64_t>(y[i].weight));
      }
    }
  }
  // The generator and the innovation counters came back too.
  Population continued = original.population;
  for (int i = 0; i < 5; ++i) {
    continued.mutate(static_cast<std::size_t>(i));
    back.population.mutate(static_cast<std::size_t>(i));
  }
  EXPECT_TRUE(continued == back.population);
}

TEST(PopulationFile, WritesAndReadsFiles) {
  const auto directory = std::filesystem::temp_directory_path() / "dancevo_neat_population_test";
  std::filesystem::create_directories(directory);
  const auto path = directory / "pop.json";
  const PopulationFile original = sample();
  write_population_file(path, original);
  EXPECT_TRUE(read_population_file(path).population == original.population);
  std::filesystem::remove_all(directory);
}

TEST(PopulationFile, ReadsTheCommittedSample) {
  const PopulationFile file = read_population_file(std::filesystem::path(DANCEVO_TEST_DATA) /
                                                   "neat" / "midi_population.json");
  EXPECT_EQ(file.population.kind(), InputKind::midi);
  EXPECT_EQ(file.population.generation_count(), 4u);
  EXPECT_EQ(file.population.generation(3).parent, std::optional<std::size_t>(1));
  EXPECT_EQ(file.song["title"], "sample");
}

std::string problem_after(const std::function<void(json&)>& spoil) {
  json document = json::parse(format_population(sample()));
  spoil(document);
  try {
    parse_population(document.dump(), "pop.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("pop.json"));
    return error.problem();
  }
  return "(accepted)";
}

#define EXPECT_PROBLEM(problem, part) \
  EXPECT_NE((problem).find(part), std::string::npos) << "problem: " << (problem)

TEST(BadPopulationFile, HeaderProblems) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["format"] = "dance-evolution/dancer"; }),
                 "expected \"dance-evolution/population\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = 3; }), "version 3 is newer");
  EXPECT_PROBLEM(problem_after([](json& d) { d["inputs"]["count"] = 16; }), "wrong input count 16");
  EXPECT_PROBLEM(problem_after([](json& d) { d.erase("song"); }), "missing field \"song\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["outputs"] = 30; }), "humanoid-34 drives 34");
}

TEST(BadPopulationFile, GeneratorAndHistoryProblems) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["random"]["state"][2] = "12"; }),
                 "random.state[2]: must be 16 hexadecimal digits");
  EXPECT_PROBLEM(problem_after([](json& d) { d["random"]["state"].erase(3); }),
                 "random.state: must hold 4 words");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["random"]["state"] = {"0000000000000000", "0000000000000000",
                                           "0000000000000000", "0000000000000000"};
                 }),
                 "all zero");
  EXPECT_PROBLEM(problem_after([](json& d) { d["random"]["algorithm"] = "mt19937"; }),
                 "unknown generator");
  EXPECT_PROBLEM(problem_after([](json& d) { d["innovation"]["next_innovation"] = 171; }),
                 "is not below the history's next innovation");
  EXPECT_PROBLEM(problem_after([](json& d) { d["innovation"]["next_node_id"] = 39; }),
                 "is not below the history's next node id");
}

TEST(BadPopulationFile, TreeProblems) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["current_generation"] = 99; }),
                 "the current generation 99 does not exist");
  EXPECT_PROBLEM(problem_after([](json& d) { d["generations"][3]["parent"] = 5; }),
                 "generation 3: its parent must be an earlier generation");
  EXPECT_PROBLEM(problem_after([](json& d) { d["generations"][2]["dancers"].erase(1); }),
                 "generations[2].dancers: must list exactly 5 dancers");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["generations"][2]["dancers"][1]["parents"][0]["generation"] = 8;
                 }),
                 "generation 2, slot 1: a parent must be a slot 0..4 of an earlier generation");
  EXPECT_PROBLEM(problem_after([](json& d) { d["generations"][1]["breeding"] = "magic"; }),
                 "unknown breeding \"magic\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["generations"].clear(); }), "no generations");
}

TEST(BadPopulationFile, GenomeAndParameterProblemsNameTheirPlace) {
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["generations"][1]["dancers"][3]["genome"]["connections"][2]["weight"] = "NaN";
                 }),
                 "generations[1].dancers[3].genome.connections[2].weight: must be a number");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["generations"][1]["dancers"][3]["genome"]["connections"][2]["target"] = 4000;
                 }),
                 "generations[1].dancers[3].genome: connection 2 goes to unknown node id 4000");
  EXPECT_PROBLEM(
      problem_after([](json& d) { d["parameters"]["mutation"]["add_node_probability"] = 1.5; }),
      "mutation.add_node_probability must be between 0 and 1");
  EXPECT_PROBLEM(problem_after([](json& d) { d["parameters"]["crossover"].clear(); }),
                 "parameters.crossover: missing field \"disabled_gene_stays_disabled\"");
}

}  // namespace
}  // namespace dancevo::neat
