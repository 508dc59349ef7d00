#include "formats/dancer_file.hpp"

#include <bit>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "formats/timestamp.hpp"

namespace dancevo::formats {
namespace {

using nlohmann::json;

DancerFile sample_dancer(InputKind kind = InputKind::audio) {
  neat::Population population =
      neat::Population::random(kind, {kind == InputKind::audio ? 16u : 4u, 34}, 21);
  for (int i = 0; i < 12; ++i) population.mutate(static_cast<std::size_t>(i % 5), 0.8);
  DancerFile dancer =
      extract_dancer(population, 2, "Twirly", json{{"preset", "musical"}, {"bands", {1, 2, 3}}});
  return dancer;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(DancerFile, RoundTripIsBitExact) {
  DancerFile dancer = sample_dancer();
  // Weights that need every digit, and the awkward ones.
  const double awkward[] = {
      0.1, 1.0 / 3.0, -0.0, 5e-324, 1e-300, -7.999999999999999, std::nextafter(1.0, 2.0)};
  for (std::size_t i = 0; i < std::size(awkward); ++i) {
    dancer.genome.connections[i].weight = awkward[i];
  }
  const DancerFile back = parse_dancer(format_dancer(dancer));
  EXPECT_EQ(back, dancer);
  ASSERT_EQ(back.genome.connections.size(), dancer.genome.connections.size());
  for (std::size_t i = 0; i < back.genome.connections.size(); ++i) {
    ASSERT_EQ(bits(back.genome.connections[i].weight), bits(dancer.genome.connections[i].weight))
        << i;
  }
  EXPECT_EQ(format_dancer(back), format_dancer(dancer));
}

TEST(DancerFile, KeepsHearingUntouched) {
  DancerFile dancer = sample_dancer();
  dancer.hearing = json::parse(R"({"preset": "musical", "nested": {"deep": [1, 2.5, null, "é"]},
                                   "big": 12345678901234567890, "flag": false})");
  const DancerFile back = parse_dancer(format_dancer(dancer));
  EXPECT_EQ(back.hearing, dancer.hearing);
  EXPECT_EQ(back.hearing.dump(), dancer.hearing.dump());
}

TEST(DancerFile, MidiDancerRoundTrips) {
  const DancerFile dancer = sample_dancer(InputKind::midi);
  EXPECT_EQ(dancer.genome.count(neat::NodeKind::input), 4u);
  EXPECT_EQ(parse_dancer(format_dancer(dancer)), dancer);
}

TEST(DancerFile, ExtractStampsNameTimeAndParents) {
  const DancerFile dancer = sample_dancer();
  EXPECT_EQ(dancer.metadata.name, "Twirly");
  EXPECT_TRUE(is_utc_timestamp(dancer.metadata.created)) << dancer.metadata.created;
  EXPECT_EQ(dancer.metadata.parents, (std::vector<neat::SlotRef>{{11, 1}}));
  EXPECT_EQ(dancer.channel_map, "humanoid-34");
}

TEST(DancerFile, WritesAndReadsFiles) {
  const auto directory = std::filesystem::temp_directory_path() / "dancevo_neat_dancer_test";
  std::filesystem::create_directories(directory);
  const auto path = directory / "twirly.json";
  const DancerFile dancer = sample_dancer();
  write_dancer_file(path, dancer);
  EXPECT_EQ(read_dancer_file(path), dancer);
  std::filesystem::remove_all(directory);
}

TEST(DancerFile, RefusesToWriteAnInvalidDancer) {
  DancerFile dancer = sample_dancer();
  dancer.kind = InputKind::midi;  // but 16 inputs
  EXPECT_THROW(format_dancer(dancer), std::invalid_argument);
  dancer = sample_dancer();
  dancer.hearing = json::array();
  EXPECT_THROW(format_dancer(dancer), std::invalid_argument);
}

TEST(DancerFile, ReadsTheCommittedSamples) {
  const std::filesystem::path data = DANCEVO_TEST_DATA;
  const DancerFile audio = read_dancer_file(data / "neat" / "audio_dancer.json");
  EXPECT_EQ(audio.kind, InputKind::audio);
  EXPECT_EQ(audio.genome.connections.size(), 578u);
  const DancerFile midi = read_dancer_file(data / "neat" / "midi_dancer.json");
  EXPECT_EQ(midi.kind, InputKind::midi);
  EXPECT_GT(midi.genome.count(neat::NodeKind::hidden), 0u);
  // Both are version 1 files: they dance the paper model, not grounded, as before.
  EXPECT_EQ(audio.motion, motion::Motion{});
  EXPECT_EQ(midi.motion, motion::Motion{});
}

TEST(DancerFile, RecordsHowTheDancerMoves) {
  DancerFile dancer = sample_dancer();
  dancer.motion = motion::default_motion();
  dancer.motion.musical.quiet_reach = 0.625;
  const std::string text = format_dancer(dancer);
  EXPECT_EQ(json::parse(text)["version"], 2);
  EXPECT_EQ(parse_dancer(text).motion, dancer.motion);
  dancer.motion = motion::Motion{};
  const json paper = json::parse(format_dancer(dancer))["motion"];
  EXPECT_EQ(paper, (json{{"model", "paper"}, {"grounded", false}}));
}

// --- Bad files: each must fail with an InputError naming the file and the problem.

std::string problem_of(const std::string& text) {
  try {
    parse_dancer(text, "bad.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("bad.json"));
    EXPECT_EQ(std::string(error.what()), "bad.json: " + error.problem());
    return error.problem();
  }
  return "(accepted)";
}

std::string problem_after(const std::function<void(json&)>& spoil) {
  json document = json::parse(format_dancer(sample_dancer()));
  spoil(document);
  return problem_of(document.dump(2));
}

#define EXPECT_PROBLEM(problem, part) \
  EXPECT_NE((problem).find(part), std::string::npos) << "problem: " << (problem)

TEST(BadDancerFile, NotJsonGivesLineAndColumn) {
  EXPECT_PROBLEM(problem_of("{\"format\": "), "not JSON (line 1, column 12)");
  EXPECT_PROBLEM(problem_of("{\n  \"format\": dancer\n}"), "not JSON (line 2, column 13)");
  EXPECT_PROBLEM(problem_of(""), "not JSON");
}

TEST(BadDancerFile, NotAnObject) {
  EXPECT_PROBLEM(problem_of("[1, 2]"), "must be an object, not an array");
}

TEST(BadDancerFile, MissingFields) {
  EXPECT_PROBLEM(problem_after([](json& d) { d.erase("genome"); }), "missing field \"genome\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d.erase("format"); }), "missing field \"format\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][4].erase("weight"); }),
                 "genome.connections[4]: missing field \"weight\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["metadata"].erase("created"); }),
                 "metadata: missing field \"created\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["inputs"].erase("count"); }),
                 "inputs: missing field \"count\"");
}

TEST(BadDancerFile, WrongTypes) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = "1"; }),
                 "version: must be a whole number >= 0, not a string");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][0]["enabled"] = 1; }),
                 "genome.connections[0].enabled: must be true or false, not a number");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["nodes"] = json::object(); }),
                 "genome.nodes: must be an array, not an object");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["nodes"][3]["id"] = -3; }),
                 "genome.nodes[3].id: must be a whole number >= 0, not the number -3");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["nodes"][3]["id"] = 2.5; }),
                 "genome.nodes[3].id: must be a whole number");
  EXPECT_PROBLEM(problem_after([](json& d) { d["hearing"] = "musical"; }),
                 "hearing: must be an object, not a string");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["nodes"][51]["kind"] = "neuron"; }),
                 "unknown node kind \"neuron\"");
}

TEST(BadDancerFile, NaNAndInfiniteWeights) {
  // JSON has no NaN or infinity: what a file can hold is a string, or a number
  // too large for a double.
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][3]["weight"] = "NaN"; }),
                 "genome.connections[3].weight: must be a number, not a string");
  EXPECT_PROBLEM(
      problem_after([](json& d) { d["genome"]["connections"][3]["weight"] = "Infinity"; }),
      "must be a number, not a string");
  std::string text = format_dancer(sample_dancer());
  const auto at = text.find("\"weight\":") + 9;
  const std::string huge = text.substr(0, at) + "1e999" + text.substr(text.find(',', at));
  EXPECT_PROBLEM(problem_of(huge), "the number 1e999");
  EXPECT_PROBLEM(problem_of(huge), "must be finite");
  const std::string negative = text.substr(0, at) + "-1e400" + text.substr(text.find(',', at));
  EXPECT_PROBLEM(problem_of(negative), "must be finite");
  EXPECT_PROBLEM(problem_of("{\"format\": NaN}"), "not JSON");
}

TEST(BadDancerFile, UnknownNodeAndDanglingConnection) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][7]["source"] = 999; }),
                 "comes from unknown node id 999 (dangling connection)");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][7]["target"] = 77777; }),
                 "goes to unknown node id 77777 (dangling connection)");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][7]["target"] = 2; }),
                 "goes into input or bias node 2");
}

TEST(BadDancerFile, DuplicateIdsAndInnovations) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["nodes"][5]["id"] = 4; }),
                 "duplicate node id 4");
  EXPECT_PROBLEM(problem_after([](json& d) { d["genome"]["connections"][9]["innovation"] = 8; }),
                 "duplicate innovation 8");
  EXPECT_PROBLEM(problem_after([](json& d) {
                   auto copy = d["genome"]["connections"][0];
                   copy["innovation"] = 99999;
                   d["genome"]["connections"].push_back(copy);
                 }),
                 "two connections from node 0 to node 17");
  EXPECT_PROBLEM(problem_of("{\"format\": \"dance-evolution/dancer\", \"format\": \"x\"}"),
                 "the key \"format\" appears twice");
}

TEST(BadDancerFile, WrongInputCountForTheKind) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["inputs"]["kind"] = "midi"; }),
                 "inputs.count: wrong input count 16: midi dancers have 4 inputs");
  EXPECT_PROBLEM(problem_after([](json& d) { d["inputs"]["count"] = 15; }),
                 "wrong input count 15: audio dancers have 16 inputs");
  EXPECT_PROBLEM(problem_after([](json& d) { d["inputs"]["kind"] = "video"; }),
                 "unknown input kind \"video\"");
  // The header says audio but the genome hears 4 inputs.
  json midi = json::parse(format_dancer(sample_dancer(InputKind::midi)));
  midi["inputs"] = {{"kind", "audio"}, {"count", 16}};
  EXPECT_PROBLEM(problem_of(midi.dump()), "genome: has 4 input nodes but inputs.count is 16");
}

TEST(BadDancerFile, WrongOutputCountForTheChannelMap) {
  EXPECT_PROBLEM(problem_after([](json& d) {
                   auto& nodes = d["genome"]["nodes"];
                   nodes.erase(nodes.begin() + 50);  // output 50: drop its links too
                   auto& links = d["genome"]["connections"];
                   for (auto it = links.begin(); it != links.end();) {
                     it = (*it)["target"] == 50 || (*it)["source"] == 50 ? links.erase(it) : it + 1;
                   }
                 }),
                 "has 33 output nodes but humanoid-34 drives 34 channels");
}

TEST(BadDancerFile, NewerVersionAndWrongFormat) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = 3; }),
                 "version: version 3 is newer than this program supports (up to 2)");
  EXPECT_PROBLEM(problem_after([](json& d) { d["version"] = 0; }), "version: must be 1 or more");
  EXPECT_PROBLEM(problem_after([](json& d) { d["format"] = "dance-evolution/population"; }),
                 "format: is \"dance-evolution/population\", expected \"dance-evolution/dancer\"");
}

TEST(BadDancerFile, BadMotion) {
  EXPECT_PROBLEM(problem_after([](json& d) { d.erase("motion"); }), "missing field \"motion\"");
  EXPECT_PROBLEM(problem_after([](json& d) { d["motion"]["model"] = "robot"; }),
                 "motion.model: unknown motion model \"robot\" (paper or musical)");
  EXPECT_PROBLEM(problem_after([](json& d) { d["motion"]["grounded"] = "yes"; }),
                 "motion.grounded: must be");
  EXPECT_PROBLEM(problem_after([](json& d) { d["motion"]["model"] = "musical"; }),
                 "motion: missing field \"musical\"");
  const auto musical = [](json& d) {
    d["motion"] = json::parse(format_dancer([] {
      DancerFile m = sample_dancer();
      m.motion = motion::default_motion();
      return m;
    }()))["motion"];
  };
  EXPECT_PROBLEM(problem_after([&](json& d) {
                   musical(d);
                   d["motion"]["musical"].erase("accent_peak");
                 }),
                 "motion.musical: missing field \"accent_peak\"");
  EXPECT_PROBLEM(problem_after([&](json& d) {
                   musical(d);
                   d["motion"]["musical"]["accent_floor"] = 2.0;
                 }),
                 "motion.musical: accent_floor must be a number in [0, 1]");
  // A version 1 file has no motion field, and needs none.
  EXPECT_EQ(problem_after([](json& d) {
              d["version"] = 1;
              d.erase("motion");
            }),
            "(accepted)");
}

TEST(BadDancerFile, BadMetadata) {
  EXPECT_PROBLEM(problem_after([](json& d) { d["metadata"]["created"] = "yesterday"; }),
                 "metadata.created: must be an ISO 8601 UTC time");
  EXPECT_PROBLEM(problem_after([](json& d) { d["metadata"]["created"] = "2025-13-01T00:00:00Z"; }),
                 "ISO 8601");
  EXPECT_PROBLEM(problem_after([](json& d) { d["metadata"]["parents"][0]["slot"] = 5; }),
                 "metadata.parents[0].slot: must be at most 4");
}

TEST(BadDancerFile, MissingFileIsAnInputError) {
  const std::filesystem::path path = "/nonexistent/dancer.json";
  try {
    read_dancer_file(path);
    FAIL() << "accepted a missing file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_PROBLEM(error.problem(), "cannot open");
  }
}

// The committed bad samples (tests/data/neat/bad/), for tools that want files.
TEST(BadDancerFile, CommittedSamplesAreRejected) {
  const std::filesystem::path bad = std::filesystem::path(DANCEVO_TEST_DATA) / "neat" / "bad";
  const std::pair<const char*, const char*> expected[] = {
      {"not_json.json", "not JSON (line 3, column"},
      {"missing_genome.json", "missing field \"genome\""},
      {"unknown_node.json", "unknown node id 999"},
      {"dangling_connection.json", "goes to unknown node id 4242 (dangling connection)"},
      {"nan_weight.json", "weight: must be a number, not a string"},
      {"infinite_weight.json", "the number 1e999"},
      {"wrong_input_count.json", "wrong input count 16: midi dancers have 4 inputs"},
      {"newer_version.json", "version 7 is newer than this program supports"},
      {"wrong_format.json", "expected \"dance-evolution/dancer\""},
      {"duplicate_innovation.json", "duplicate innovation"},
  };
  for (const auto& [name, part] : expected) {
    try {
      read_dancer_file(bad / name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), bad / name);
      EXPECT_PROBLEM(error.problem(), part) << " in " << name;
    }
  }
}

}  // namespace
}  // namespace dancevo::formats
