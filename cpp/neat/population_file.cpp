#include "neat/population_file.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "neat/file_header.hpp"
#include "neat/genome_json.hpp"
#include "neat/input_kinds.hpp"
#include "neat/json_reader.hpp"
#include "neat/json_writer.hpp"
#include "neat/parameters_json.hpp"
#include "neat/slot_json.hpp"

namespace dancevo::neat {

namespace {

constexpr std::string_view kRandomAlgorithm = "xoshiro256**";

constexpr std::array<std::pair<Breeding, std::string_view>, 4> kBreedingNames{{
    {Breeding::random, "random"},
    {Breeding::founders, "founders"},
    {Breeding::mutation, "mutation"},
    {Breeding::crossover, "crossover"},
}};

std::string_view breeding_name(Breeding breeding) {
  for (const auto& [b, name] : kBreedingNames) {
    if (b == breeding) return name;
  }
  return "mutation";
}

Breeding breeding_from(const JsonReader& reader) {
  const std::string text = reader.string();
  for (const auto& [breeding, name] : kBreedingNames) {
    if (name == text) return breeding;
  }
  reader.fail("unknown breeding \"" + text + "\" (random, founders, mutation or crossover)");
}

std::string hex(std::uint64_t word) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(word));
  return text;
}

template <typename T>
nlohmann::ordered_json optional_to_json(const std::optional<T>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json generation_to_json(const Generation& g) {
  nlohmann::ordered_json dancers = nlohmann::ordered_json::array();
  for (const auto& d : g.dancers) {
    dancers.push_back(
        {{"genome", genome_to_json(d.genome)}, {"parents", slots_to_json(d.parents)}});
  }
  return {{"parent", optional_to_json(g.parent)},
          {"breeding", breeding_name(g.breeding)},
          {"pick", optional_to_json(g.pick)},
          {"power", optional_to_json(g.power)},
          {"dancers", std::move(dancers)}};
}

Generation generation_from_json(const JsonReader& reader) {
  Generation g;
  const JsonReader parent = reader.field("parent");
  if (!parent.json().is_null()) g.parent = parent.unsigned_integer(1u << 30);
  g.breeding = breeding_from(reader.field("breeding"));
  const JsonReader pick = reader.field("pick");
  if (!pick.json().is_null()) g.pick = pick.unsigned_integer(kPopulationSize - 1);
  const JsonReader power = reader.field("power");
  if (!power.json().is_null()) g.power = power.finite_number();
  const JsonReader dancers = reader.field("dancers");
  if (dancers.array_size() != kPopulationSize) {
    dancers.fail("must list exactly " + std::to_string(kPopulationSize) + " dancers");
  }
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    const JsonReader dancer = dancers.element(s);
    g.dancers[s].genome = genome_from_json(dancer.field("genome"));
    g.dancers[s].parents = slots_from_json(dancer.field("parents"));
  }
  return g;
}

nlohmann::ordered_json population_to_json(const PopulationFile& file) {
  const PopulationState state = file.population.state();
  nlohmann::ordered_json words = nlohmann::ordered_json::array();
  for (const auto word : state.random) words.push_back(hex(word));
  nlohmann::ordered_json generations = nlohmann::ordered_json::array();
  for (const auto& g : state.generations) generations.push_back(generation_to_json(g));
  return {
      {"format", kPopulationFormat},
      {"version", kPopulationVersion},
      {"inputs", inputs_to_json(state.kind, state.shape.inputs)},
      {"outputs", state.shape.outputs},
      {"channel_map", file.channel_map},
      {"hearing", opaque_object(file.hearing, "hearing")},
      {"song", opaque_object(file.song, "song")},
      {"parameters", parameters_to_json(state.parameters)},
      {"random", {{"algorithm", kRandomAlgorithm}, {"state", std::move(words)}}},
      {"innovation",
       {{"next_node_id", state.next_node_id}, {"next_innovation", state.next_innovation}}},
      {"current_generation", state.current},
      {"generations", std::move(generations)},
  };
}

}  // namespace

std::string format_population(const PopulationFile& file) {
  // The Population itself is valid by construction; only the parts beside it
  // are checked here (reparsing a large file to check it would double the cost).
  const auto& outputs = file.population.shape().outputs;
  if (file.channel_map.empty()) throw std::invalid_argument("the channel map name is empty");
  if (file.channel_map == kHumanoidChannelMap && outputs != kHumanoidOutputs) {
    throw std::invalid_argument("humanoid-34 needs 34 outputs");
  }
  if (file.population.shape().inputs != standard_input_count(file.population.kind())) {
    throw std::invalid_argument("the population's input count does not match its kind");
  }
  return format_json_document(population_to_json(file));
}

PopulationFile parse_population(std::string_view text, const std::filesystem::path& file) {
  const nlohmann::json document = parse_json(text, file);
  const JsonReader root(document, file);
  check_format(root, kPopulationFormat, kPopulationVersion);
  PopulationState state;
  const InputsHeader inputs = read_inputs(root);
  state.kind = inputs.kind;
  state.shape.inputs = inputs.count;
  state.shape.outputs = static_cast<std::size_t>(root.field("outputs").unsigned_integer(1u << 20));
  const std::string channel_map = root.field("channel_map").string();
  if (channel_map.empty()) root.field("channel_map").fail("must not be empty");
  if (channel_map == kHumanoidChannelMap && state.shape.outputs != kHumanoidOutputs) {
    root.field("outputs").fail(std::string(kHumanoidChannelMap) + " drives " +
                               std::to_string(kHumanoidOutputs) + " channels");
  }
  nlohmann::json hearing = root.field("hearing").object();
  nlohmann::json song = root.field("song").object();
  state.parameters = parameters_from_json(root.field("parameters"));

  const JsonReader random = root.field("random");
  const std::string algorithm = random.field("algorithm").string();
  if (algorithm != kRandomAlgorithm) {
    random.field("algorithm").fail("unknown generator \"" + algorithm + "\"");
  }
  const JsonReader words = random.field("state");
  if (words.array_size() != state.random.size()) words.fail("must hold 4 words");
  for (std::size_t i = 0; i < state.random.size(); ++i)
    state.random[i] = words.element(i).hex_word();

  const JsonReader innovation = root.field("innovation");
  state.next_node_id =
      static_cast<NodeId>(innovation.field("next_node_id").unsigned_integer(0xFFFFFFFFu));
  state.next_innovation = innovation.field("next_innovation").unsigned_integer();
  state.current = static_cast<std::size_t>(root.field("current_generation").unsigned_integer());

  const JsonReader generations = root.field("generations");
  state.generations.reserve(generations.array_size());
  for (std::size_t g = 0; g < generations.array_size(); ++g) {
    state.generations.push_back(generation_from_json(generations.element(g)));
  }
  if (const auto problem = find_population_problem(state)) throw InputError(file, *problem);
  return PopulationFile{Population(std::move(state)), channel_map, std::move(hearing),
                        std::move(song)};
}

PopulationFile read_population_file(const std::filesystem::path& file) {
  return parse_population(read_text_file(file), file);
}

void write_population_file(const std::filesystem::path& file, const PopulationFile& population) {
  write_file_atomically(file, format_population(population));
}

}  // namespace dancevo::neat
