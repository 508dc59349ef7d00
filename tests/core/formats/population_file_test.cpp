#include "formats/population_file.hpp"

#include <bit>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "common/json_reader.hpp"

namespace dancevo::formats {
namespace {

using nlohmann::json;

PopulationFile sample(std::uint64_t seed = 31) {
  // MIDI dancers keep the files small and the tests quick.
  neat::Population population = neat::Population::random(InputKind::midi, {4, 34}, seed);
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
    for (std::size_t s = 0; s < neat::kPopulationSize; ++s) {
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
  neat::Population continued = original.population;
  for (int i = 0; i < 5; ++i) {
    continued.mutate(static_cast<std::size_t>(i));
    back.population.mutate(static_cast<std::size_t>(i));
  }
  EXPECT_TRUE(continued == back.population);
}

// Every weight the format must carry exactly, including ones nlohmann's own
// writer would give a digit too many (so the shortest form is really needed).
TEST(PopulationFile, RoundTripKeepsTrickyWeightsBitExact) {
  neat::PopulationState state = sample().population.state();
  const std::vector<double> tricky = {-0.0,
                                      0.1,
                                      1.0 / 3.0,
                                      -9.634858737261887e-05,
                                      2.8392698037250508,
                                      5.5815053288693814,
                                      -0.31517191200731143,
                                      0.44354547750022433,
                                      5e-324,
                                      1.7976931348623157e308,
                                      8.0,
                                      -1.0,
                                      std::nextafter(1.0, 2.0)};
  auto& connections = state.generations[2].dancers[1].genome.connections;
  ASSERT_GE(connections.size(), tricky.size());
  for (std::size_t i = 0; i < tricky.size(); ++i) connections[i].weight = tricky[i];
  const PopulationFile original{neat::Population(state), "humanoid-34", json::object(),
                                json::object()};
  const std::string text = format_population(original);
  const PopulationFile read = parse_population(text);
  const auto& back = read.population.generation(2).dancers[1].genome.connections;
  for (std::size_t i = 0; i < tricky.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[i].weight), std::bit_cast<std::uint64_t>(tricky[i]))
        << "weight " << i;
  }
  // Shortest: the 17-digit forms above that have a 16-digit one are written with 16.
  EXPECT_NE(text.find(",2.839269803725051,"), std::string::npos);
  EXPECT_NE(text.find(",-0.0,"), std::string::npos);
  EXPECT_NE(text.find(",8.0,"), std::string::npos);
}

// Counts the lines that hold exactly one table row.
std::size_t row_lines(const std::string& text) {
  std::size_t rows = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.front() == '[') {
      const json row = json::parse(line.back() == ',' ? line.substr(0, line.size() - 1) : line);
      EXPECT_TRUE(row.is_array() && (row.size() == 2 || row.size() == 5)) << line;
      ++rows;
    }
    start = end + 1;
  }
  return rows;
}

TEST(PopulationFile, WritesVersion5TablesOneRowPerLineAndKeptDancersOnce) {
  const PopulationFile original = sample();
  const std::string text = format_population(original);
  const json document = json::parse(text);
  EXPECT_EQ(document["version"], 5);
  const auto& generations = original.population.generations();
  std::size_t expected_rows = 0;
  for (std::size_t g = 0; g < generations.size(); ++g) {
    for (std::size_t s = 0; s < neat::kPopulationSize; ++s) {
      const neat::Dancer& dancer = generations[g].dancers[s];
      const json& genome = document["generations"][g]["dancers"][s]["genome"];
      // The dancer a breeding step keeps is its parent's genome: written as a
      // reference to where that genome is written out.
      const bool kept = generations[g].pick == s;
      ASSERT_EQ(genome.contains("same_as"), kept) << "generation " << g << ", slot " << s;
      if (kept) {
        const json& same_as = genome["same_as"];
        const json& target = document["generations"][same_as["generation"].get<std::size_t>()]
                                     ["dancers"][same_as["slot"].get<std::size_t>()]["genome"];
        EXPECT_TRUE(target.contains("connections"));
        EXPECT_LT(same_as["generation"].get<std::size_t>(), g);
        continue;
      }
      EXPECT_EQ(genome["nodes"]["columns"], json({"id", "kind"}));
      EXPECT_EQ(genome["connections"]["columns"],
                json({"source", "target", "weight", "enabled", "innovation"}));
      ASSERT_EQ(genome["connections"]["rows"].size(), dancer.genome.connections.size());
      const json& row = genome["connections"]["rows"][3];
      const neat::ConnectionGene& gene = dancer.genome.connections[3];
      EXPECT_EQ(row, json({gene.source, gene.target, gene.weight, gene.enabled, gene.innovation}));
      expected_rows += dancer.genome.nodes.size() + dancer.genome.connections.size();
    }
  }
  EXPECT_EQ(row_lines(text), expected_rows);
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

// A saved dancer put into a slot (breeding "loaded") is written and read back
// like any other generation.
TEST(PopulationFile, ALoadedDancerReadsBack) {
  neat::Population donor = neat::Population::random(InputKind::audio, {16, 34}, 99);
  for (std::size_t pick : {0u, 2u, 4u}) donor.mutate(pick, 0.9);
  neat::Population population = neat::Population::random(InputKind::audio, {16, 34}, 5);
  population.mutate(1);
  population.load(3, donor.dancer(2).genome);
  population.crossover(3);
  const std::string text = format_population(PopulationFile{.population = population});
  EXPECT_NE(text.find("\"loaded\""), std::string::npos);
  EXPECT_EQ(parse_population(text).population, population);
}

std::filesystem::path sample_path(const char* name) {
  return std::filesystem::path(DANCEVO_TEST_DATA) / "neat" / name;
}

TEST(PopulationFile, ReadsTheCommittedVersion1Sample) {
  const PopulationFile file = read_population_file(sample_path("midi_population_v1.json"));
  EXPECT_EQ(json::parse(read_text_file(sample_path("midi_population_v1.json")))["version"], 1);
  EXPECT_EQ(file.population.kind(), InputKind::midi);
  EXPECT_EQ(file.population.generation_count(), 4u);
  EXPECT_EQ(file.population.generation(3).parent, std::optional<std::size_t>(1));
  EXPECT_EQ(file.population.generation(3).dancers[2].genome.connections.size(), 171u);
  EXPECT_EQ(file.song["title"], "sample");
}

// The same population saved by versions 1 to 5 (each made from the one
// before); reading them must give the same population, dancing the paper model
// as it always did, and writing any gives the committed version 5 text, so a
// change of the writer shows here.
TEST(PopulationFile, Versions1To4MigrateToTheCommittedVersion5Sample) {
  const PopulationFile v1 = read_population_file(sample_path("midi_population_v1.json"));
  const PopulationFile v2 = read_population_file(sample_path("midi_population_v2.json"));
  const PopulationFile v3 = read_population_file(sample_path("midi_population_v3.json"));
  const PopulationFile v4 = read_population_file(sample_path("midi_population_v4.json"));
  const PopulationFile v5 = read_population_file(sample_path("midi_population.json"));
  const std::string committed = read_text_file(sample_path("midi_population.json"));
  for (const PopulationFile* older : {&v1, &v2, &v3, &v4}) {
    EXPECT_TRUE(older->population == v5.population);
    EXPECT_EQ(older->motion, motion::Motion{});
    EXPECT_EQ(format_population(*older), committed);
  }
  EXPECT_EQ(v5.motion, motion::Motion{});
  EXPECT_EQ(v1.song, v2.song);
  EXPECT_EQ(v1.hearing, v2.hearing);
}

// A parts-mutation names the outputs it changed (version 5) and reads back as
// bred; a version 4 file cannot say it, so its mutations name none.
TEST(PopulationFile, APartsMutationKeepsItsOutputs) {
  PopulationFile file = sample();
  const std::vector<std::size_t> arms{3, 1, 2};
  file.population.mutate(0, 0.5, arms);
  const auto& bred = file.population.current();
  EXPECT_EQ(bred.outputs, (std::vector<std::size_t>{1, 2, 3}));
  const std::string text = format_population(file);
  const PopulationFile read = parse_population(text);
  EXPECT_TRUE(read.population == file.population);
  json document = json::parse(text);
  const std::size_t last = file.population.current_index();
  EXPECT_EQ(document["generations"][last]["outputs"], json::array({1, 2, 3}));
  EXPECT_FALSE(document["generations"][0].contains("outputs"));
  document["version"] = 4;
  const PopulationFile v4 = parse_population(document.dump());
  EXPECT_TRUE(v4.population.current().outputs.empty());
  // A mutation of the whole body names none, given every output or none.
  std::vector<std::size_t> every(file.population.shape().outputs);
  for (std::size_t k = 0; k < every.size(); ++k) every[k] = k;
  EXPECT_TRUE(file.population.mutate(1, 0.5, every).outputs.empty());
  EXPECT_TRUE(file.population.mutate(1, 0.5).outputs.empty());
}

TEST(PopulationFile, KeepsItsMotionModelAndEveryMusicalParameter) {
  PopulationFile original = sample();
  original.motion = motion::default_motion();
  original.motion.musical.accent_floor = 0.375;  // not a default: it must survive as it is
  const PopulationFile read = parse_population(format_population(original));
  EXPECT_EQ(read.motion, original.motion);
  const json document = json::parse(format_population(original));
  EXPECT_EQ(document["motion"]["model"], "musical");
  EXPECT_EQ(document["motion"]["grounded"], true);
  EXPECT_EQ(document["motion"]["musical"].size(), motion::musical_parameter_fields().size());
}

std::string problem_of(const std::string& text) {
  try {
    parse_population(text, "pop.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("pop.json"));
    EXPECT_EQ(std::string(error.what()), "pop.json: " + error.problem());
    return error.problem();
  }
  return "(accepted)";
}

// A version 2 file written by us, spoilt.
std::string problem_after(const std::function<void(json&)>& spoil) {
  json document = json::parse(format_population(sample()));
  // The places the tests spoil must hold tables (slot 1 is never the kept one).
  EXPECT_TRUE(document["generations"][2]["dancers"][1]["genome"].contains("connections"));
  EXPECT_TRUE(document["generations"][1]["dancers"][3]["genome"].contains("connections"));
  spoil(document);
  return problem_of(document.dump());
}

// The committed version 1 sample, spoilt.
std::string problem_after_v1(const std::function<void(json&)>& spoil) {
  json document = json::parse(read_text_file(sample_path("midi_population_v1.json")));
  spoil(document);
  return problem_of(document.dump());
}

TEST(PopulationFile, GraftGenerationsRoundTripWithTheirOutputs) {
  PopulationFile original = sample();
  original.population.graft(1, std::vector<std::size_t>{24, 25, 26, 27, 28});
  original.population.go_to(2);
  original.population.graft(4, std::vector<std::size_t>{8, 9});
  original.population.mutate(0, 0.5);
  const std::string text = format_population(original);
  const PopulationFile back = parse_population(text);
  EXPECT_TRUE(back.population == original.population);
  const json document = json::parse(text);
  const auto& graft = document["generations"][original.population.generation_count() - 2];
  EXPECT_EQ(graft["breeding"], "graft");
  EXPECT_EQ(graft["outputs"], json({8, 9}));
  EXPECT_FALSE(document["generations"][1].contains("outputs"));  // only grafts name outputs
  // Grafts came with version 4: a version 3 file cannot hold one.
  json old = document;
  old["version"] = 3;
  EXPECT_NE(problem_of(old.dump()).find("unknown breeding \"graft\""), std::string::npos);
  json unnamed = document;
  unnamed["generations"][original.population.generation_count() - 2].erase("outputs");
  EXPECT_NE(problem_of(unnamed.dump()).find("missing field \"outputs\""), std::string::npos);
}

json& connection_rows(json& d, std::size_t g, std::size_t s) {
  return d["generations"][g]["dancers"][s]["genome"]["connections"]["rows"];
}

#define EXPECT_PROBLEM(problem, part) \
  EXPECT_NE((problem).find(part), std::string::npos) << "problem: " << (problem)

TEST(BadPopulationFile, HeaderProblems) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["format"] = "dance-evolution/dancer"; }),
                 "expected \"dance-evolution/population\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = 6; }),
                 "version: version 6 is newer than this program supports (up to 5)");
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = 0; }), "version: must be 1 or more");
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

TEST(BadPopulationFile, ParameterProblemsNameTheirPlace) {
  EXPECT_PROBLEM(
      problem_after([](json& d) { d["parameters"]["mutation"]["add_node_probability"] = 1.5; }),
      "mutation.add_node_probability must be between 0 and 1");
  EXPECT_PROBLEM(problem_after([](json& d) { d["parameters"]["crossover"].clear(); }),
                 "parameters.crossover: missing field \"disabled_gene_stays_disabled\"");
}

// Every parameter of the list (neat::for_each_parameter) is written, and is
// required and typed when read; a count beyond its bound is refused.
TEST(BadPopulationFile, EveryParameterIsRequiredAndTyped) {
  const neat::NeatParameters defaults;
  const json written = json::parse(format_population(sample()))["parameters"];
  std::size_t fields = 0;
  neat::for_each_parameter(defaults, [&](const neat::ParameterField& field, const auto& value) {
    ++fields;
    const std::string group = std::string(field.group);
    const std::string name = std::string(field.name);
    const auto at = [&](json& d) -> json& {
      return group.empty() ? d["parameters"] : d["parameters"][group];
    };
    EXPECT_EQ(group.empty() ? written.at(name) : written.at(group).at(name), json(value)) << name;
    EXPECT_PROBLEM(problem_after([&](json& d) { at(d).erase(name); }),
                   (group.empty() ? "parameters" : "parameters." + group) + ": missing field \"" +
                       name + "\"");
    EXPECT_PROBLEM(problem_after([&](json& d) { at(d)[name] = "x"; }),
                   "parameters." + field.full_name() + ": must be ");
    if (field.rule == neat::ParameterRule::count) {
      EXPECT_PROBLEM(
          problem_after([&](json& d) { at(d)[name] = field.max + 1; }),
          "parameters." + field.full_name() + ": must be at most " + std::to_string(field.max));
    }
  });
  // Nothing is written that the list does not hold.
  std::size_t written_fields = 0;
  for (const auto& [key, value] : written.items())
    written_fields += value.is_object() ? value.size() : 1;
  EXPECT_EQ(written_fields, fields);
}

TEST(BadPopulationFile, Version1GenomeProblemsNameTheirPlace) {
  EXPECT_PROBLEM(problem_after_v1([](json& d) {
                   d["generations"][1]["dancers"][3]["genome"]["connections"][2]["weight"] = "NaN";
                 }),
                 "generations[1].dancers[3].genome.connections[2].weight: must be a number");
  EXPECT_PROBLEM(problem_after_v1([](json& d) {
                   d["generations"][1]["dancers"][3]["genome"]["connections"][2]["target"] = 4000;
                 }),
                 "generations[1].dancers[3].genome: connection 2 goes to unknown node id 4000");
  EXPECT_PROBLEM(problem_after_v1([](json& d) {
                   auto& connections = d["generations"][1]["dancers"][3]["genome"]["connections"];
                   connections[9]["innovation"] = connections[3]["innovation"];
                 }),
                 "generations[1].dancers[3].genome: duplicate innovation");
  // A version 1 file holds objects, not tables.
  EXPECT_PROBLEM(problem_after_v1([](json& d) {
                   d["generations"][0]["dancers"][0]["genome"] = json::parse(
                       format_population(sample()))["generations"][0]["dancers"][0]["genome"];
                 }),
                 "generations[0].dancers[0].genome.nodes: must be an array, not an object");
}

TEST(BadPopulationFile, TableRowsWithTheWrongShape) {
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 2, 1)[17].erase(4); }),
            "generations[2].dancers[1].genome.connections.rows[17]: has 4 values, expected 5");
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 2, 1)[17].push_back(1); }),
            "generations[2].dancers[1].genome.connections.rows[17]: has 6 values, expected 5");
  EXPECT_EQ(
      problem_after([](json& d) { connection_rows(d, 2, 1)[17] = 5; }),
      "generations[2].dancers[1].genome.connections.rows[17]: must be an array, not a number");
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][2]["dancers"][1]["genome"]["nodes"]["rows"][30] = json{30};
            }),
            "generations[2].dancers[1].genome.nodes.rows[30]: has 1 values, expected 2");
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][2]["dancers"][1]["genome"]["connections"]["rows"] = json::object();
            }),
            "generations[2].dancers[1].genome.connections.rows: must be an array, not an object");
}

TEST(BadPopulationFile, TableColumnsMustBeTheDocumentedOnes) {
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][2]["dancers"][1]["genome"]["connections"]["columns"] = {
                  "target", "source", "weight", "enabled", "innovation"};
            }),
            "generations[2].dancers[1].genome.connections.columns: must be "
            "[\"source\",\"target\",\"weight\",\"enabled\",\"innovation\"], not "
            "[\"target\",\"source\",\"weight\",\"enabled\",\"innovation\"]");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["generations"][2]["dancers"][1]["genome"]["connections"]["columns"].erase(4);
                 }),
                 "genome.connections.columns: must be [");
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][2]["dancers"][1]["genome"]["nodes"]["columns"] = {"id", "type"};
            }),
            "generations[2].dancers[1].genome.nodes.columns: must be [\"id\",\"kind\"], not "
            "[\"id\",\"type\"]");
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][2]["dancers"][1]["genome"]["nodes"].erase("columns");
            }),
            "generations[2].dancers[1].genome.nodes: missing field \"columns\"");
  // A version 2 file holds tables, not one object per gene.
  EXPECT_EQ(problem_after([](json& d) {
              d["generations"][1]["dancers"][3]["genome"] =
                  json::parse(read_text_file(sample_path("midi_dancer.json")))["genome"];
            }),
            "generations[1].dancers[3].genome.nodes: must be an object, not an array");
}

TEST(BadPopulationFile, TableValuesNameTheirRowAndColumn) {
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 1, 3)[2][2] = "NaN"; }),
            "generations[1].dancers[3].genome.connections.rows[2][2] (weight): "
            "must be a number, not a string");
  // nlohmann writes a NaN double as null.
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 1, 3)[2][2] = std::nan(""); }),
            "generations[1].dancers[3].genome.connections.rows[2][2] (weight): "
            "must be a number, not null");
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 1, 3)[2][3] = 1; }),
            "generations[1].dancers[3].genome.connections.rows[2][3] (enabled): "
            "must be true or false, not a number");
  EXPECT_PROBLEM(problem_after([](json& d) { connection_rows(d, 1, 3)[2][0] = -1; }),
                 "generations[1].dancers[3].genome.connections.rows[2][0] (source): "
                 "must be a whole number >= 0, not the number -1");
  EXPECT_PROBLEM(problem_after([](json& d) { connection_rows(d, 1, 3)[2][4] = 2.5; }),
                 "connections.rows[2][4] (innovation): must be a whole number >= 0");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   d["generations"][1]["dancers"][3]["genome"]["nodes"]["rows"][38][1] = "neuron";
                 }),
                 "generations[1].dancers[3].genome.nodes.rows[38][1] (kind): unknown node kind "
                 "\"neuron\"");
}

TEST(BadPopulationFile, TooLargeWeightNamesItsPlace) {
  json document = json::parse(format_population(sample()));
  connection_rows(document, 2, 1)[17][2] = 123.25;  // a marker, replaced in the text
  std::string text = document.dump();
  const auto marker = text.find("123.25");
  ASSERT_NE(marker, std::string::npos);
  text.replace(marker, 6, "1e999");
  const std::string problem = problem_of(text);
  EXPECT_PROBLEM(problem,
                 "generations[2].dancers[1].genome.connections.rows[17][2]: the number 1e999");
  EXPECT_PROBLEM(problem, "is too large: numbers must be finite");
  text.replace(marker, 5, "-1e999");
  EXPECT_PROBLEM(problem_of(text), "rows[17][2]: the number -1e999");
}

TEST(BadPopulationFile, TableGenesBreakingTheGenomeRulesNameTheirRow) {
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 2, 1)[17][1] = 4000; }),
            "generations[2].dancers[1].genome.connections.rows[17]: target 4000 is not a node of "
            "this genome (dangling connection)");
  EXPECT_EQ(problem_after([](json& d) { connection_rows(d, 2, 1)[17][0] = 40; }),
            "generations[2].dancers[1].genome.connections.rows[17]: source 40 is not a node of "
            "this genome (dangling connection)");
  EXPECT_EQ(problem_after([](json& d) {
              auto& rows = connection_rows(d, 2, 1);
              rows[17][4] = rows[3][4];
            }),
            "generations[2].dancers[1].genome.connections.rows[17]: duplicate innovation 3 (also "
            "in rows[3])");
  // The rules that concern the genome as a whole name the genome.
  EXPECT_PROBLEM(problem_after([](json& d) { connection_rows(d, 2, 1)[17][1] = 2; }),
                 "generations[2].dancers[1].genome: connection 17 goes into input or bias node 2");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   auto& rows = connection_rows(d, 2, 1);
                   rows[17][0] = rows[16][0];
                   rows[17][1] = rows[16][1];
                 }),
                 "generations[2].dancers[1].genome: two connections from node");
}

TEST(BadPopulationFile, GenomeReferencesMustPointAtAnEarlierGenomeWrittenInFull) {
  const auto reference = [](std::size_t g, std::size_t s) {
    return json{{"same_as", {{"generation", g}, {"slot", s}}}};
  };
  EXPECT_EQ(problem_after(
                [&](json& d) { d["generations"][2]["dancers"][1]["genome"] = reference(2, 0); }),
            "generations[2].dancers[1].genome.same_as.generation: must be an earlier generation");
  EXPECT_EQ(problem_after(
                [&](json& d) { d["generations"][2]["dancers"][1]["genome"] = reference(1, 7); }),
            "generations[2].dancers[1].genome.same_as.slot: must be at most 4");
  // Slot 0 of generation 1 is the dancer kept from generation 0: a reference itself.
  EXPECT_EQ(problem_after(
                [&](json& d) { d["generations"][2]["dancers"][1]["genome"] = reference(1, 0); }),
            "generations[2].dancers[1].genome.same_as: generation 1, slot 0 does not hold its "
            "genome in full (a reference must point at one that does)");
  EXPECT_EQ(problem_after([&](json& d) {
              d["generations"][2]["dancers"][1]["genome"] = {{"same_as", {{"slot", 0}}}};
            }),
            "generations[2].dancers[1].genome.same_as: missing field \"generation\"");
  // A reference to another sound genome is read as that genome: a different
  // population, but a valid one, so it is accepted. (The last generation,
  // since no later one refers to it.)
  const PopulationFile original = sample();
  const std::size_t last = original.population.generation_count() - 1;
  const std::size_t slot = *original.population.generation(last).pick == 0 ? 1 : 0;
  json document = json::parse(format_population(original));
  ASSERT_TRUE(document["generations"][last]["dancers"][slot]["genome"].contains("connections"));
  document["generations"][last]["dancers"][slot]["genome"] = reference(0, 4);
  const PopulationFile read = parse_population(document.dump());
  EXPECT_EQ(read.population.generation(last).dancers[slot].genome,
            original.population.generation(0).dancers[4].genome);
}

}  // namespace
}  // namespace dancevo::formats
