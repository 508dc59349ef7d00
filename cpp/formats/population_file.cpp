#include "formats/population_file.hpp"

#include <array>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <utility>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/json_reader.hpp"
#include "formats/file_header.hpp"
#include "formats/genome_json.hpp"
#include "formats/genome_table_json.hpp"
#include "formats/input_kinds.hpp"
#include "formats/json_writer.hpp"
#include "formats/motion_json.hpp"
#include "formats/parameters_json.hpp"
#include "formats/slot_json.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::formats {

namespace {

constexpr std::string_view kRandomAlgorithm = "xoshiro256**";

constexpr std::array<std::pair<neat::Breeding, std::string_view>, 6> kBreedingNames{{
    {neat::Breeding::random, "random"},
    {neat::Breeding::founders, "founders"},
    {neat::Breeding::mutation, "mutation"},
    {neat::Breeding::crossover, "crossover"},
    {neat::Breeding::loaded, "loaded"},
    {neat::Breeding::graft, "graft"},
}};

}  // namespace

std::string_view breeding_name(neat::Breeding breeding) noexcept {
  for (const auto& [b, name] : kBreedingNames) {
    if (b == breeding) return name;
  }
  return "mutation";
}

namespace {

// Grafts came with version 4.
neat::Breeding breeding_from(const JsonReader& reader, int version) {
  const std::string text = reader.string();
  for (const auto& [breeding, name] : kBreedingNames) {
    if (name == text && !(breeding == neat::Breeding::graft && version < 4)) return breeding;
  }
  reader.fail("unknown breeding \"" + text + "\" (random, founders, mutation, crossover, loaded" +
              (version >= 4 ? " or graft)" : " or, from version 4, graft)"));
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

// Where each dancer's genome is written out in full: a dancer identical to its
// first parent (the dancer the user picked, which every breeding step keeps)
// refers to that parent's genome instead of repeating it, which saves a fifth
// of the file. References always point at a genome written in full.
using GenomeHolders = std::vector<std::array<neat::SlotRef, neat::kPopulationSize>>;

GenomeHolders genome_holders(const std::vector<neat::Generation>& generations) {
  GenomeHolders holders(generations.size());
  for (std::size_t g = 0; g < generations.size(); ++g) {
    for (std::size_t s = 0; s < neat::kPopulationSize; ++s) {
      const neat::Dancer& dancer = generations[g].dancers[s];
      holders[g][s] = {g, s};
      if (dancer.parents.empty()) continue;
      const neat::SlotRef parent = dancer.parents.front();
      if (parent.generation < g &&
          generations[parent.generation].dancers[parent.slot].genome == dancer.genome) {
        holders[g][s] = holders[parent.generation][parent.slot];
      }
    }
  }
  return holders;
}

void append_generation(const std::vector<neat::Generation>& generations,
                       const GenomeHolders& holders, std::size_t g, std::size_t indent,
                       std::string& out) {
  const neat::Generation& generation = generations[g];
  nlohmann::ordered_json fields = {{"parent", optional_to_json(generation.parent)},
                                   {"breeding", breeding_name(generation.breeding)},
                                   {"pick", optional_to_json(generation.pick)},
                                   {"power", optional_to_json(generation.power)}};
  // Only grafts and parts-mutations name outputs, so other generations read as
  // they always did.
  if (generation.breeding == neat::Breeding::graft || !generation.outputs.empty())
    fields["outputs"] = generation.outputs;
  out.push_back('{');
  bool first = true;
  for (auto it = fields.begin(); it != fields.end(); ++it) {
    begin_item(first, indent + 2, out);
    append_key(it.key(), out);
    append_json(*it, indent + 2, out);
  }
  begin_item(first, indent + 2, out);
  append_key("dancers", out);
  out.push_back('[');
  bool first_dancer = true;
  for (std::size_t s = 0; s < neat::kPopulationSize; ++s) {
    begin_item(first_dancer, indent + 4, out);
    out.push_back('{');
    bool first_field = true;
    begin_item(first_field, indent + 6, out);
    append_key("genome", out);
    const neat::SlotRef holder = holders[g][s];
    if (holder == neat::SlotRef{g, s}) {
      append_genome_tables(generation.dancers[s].genome, indent + 6, out);
    } else {
      append_json({{"same_as", {{"generation", holder.generation}, {"slot", holder.slot}}}},
                  indent + 6, out);
    }
    begin_item(first_field, indent + 6, out);
    append_key("parents", out);
    append_json(slots_to_json(generation.dancers[s].parents), indent + 6, out);
    out.push_back('\n');
    out.append(indent + 4, ' ');
    out.push_back('}');
  }
  out.push_back('\n');
  out.append(indent + 2, ' ');
  out.append("]\n");
  out.append(indent, ' ');
  out.push_back('}');
}

std::string population_text(const PopulationFile& file) {
  const neat::Population& population = file.population;
  nlohmann::ordered_json words = nlohmann::ordered_json::array();
  for (const auto word : population.random().state()) words.push_back(hex(word));
  const nlohmann::ordered_json header = {
      {"format", kPopulationFormat},
      {"version", kPopulationVersion},
      {"inputs", inputs_to_json(population.kind(), population.shape().inputs)},
      {"outputs", population.shape().outputs},
      {"channel_map", file.channel_map},
      {"hearing", opaque_object(file.hearing, "hearing")},
      {"motion", motion_to_json(file.motion)},
      {"song", opaque_object(file.song, "song")},
      {"parameters", parameters_to_json(population.parameters())},
      {"random", {{"algorithm", kRandomAlgorithm}, {"state", std::move(words)}}},
      {"innovation",
       {{"next_node_id", population.history().next_node_id()},
        {"next_innovation", population.history().next_innovation()}}},
      {"current_generation", population.current_index()},
  };
  std::string out = "{";
  bool first = true;
  for (auto it = header.begin(); it != header.end(); ++it) {
    begin_item(first, 2, out);
    append_key(it.key(), out);
    append_json(*it, 2, out);
  }
  begin_item(first, 2, out);
  append_key("generations", out);
  out.push_back('[');
  const auto& generations = population.generations();
  const GenomeHolders holders = genome_holders(generations);
  bool first_generation = true;
  for (std::size_t g = 0; g < generations.size(); ++g) {
    begin_item(first_generation, 4, out);
    append_generation(generations, holders, g, 4, out);
  }
  out.append("\n  ]\n}\n");
  return out;
}

// Reads the generations in order, so that a genome reference can be resolved
// against the genomes read before it.
class GenerationsReader {
 public:
  explicit GenerationsReader(int version) : version_(version) {}

  void read(const JsonReader& reader) {
    neat::Generation g;
    const JsonReader parent = reader.field("parent");
    if (!parent.json().is_null()) g.parent = parent.unsigned_integer(1u << 30);
    g.breeding = breeding_from(reader.field("breeding"), version_);
    const JsonReader pick = reader.field("pick");
    if (!pick.json().is_null()) g.pick = pick.unsigned_integer(neat::kPopulationSize - 1);
    const JsonReader power = reader.field("power");
    if (!power.json().is_null()) g.power = power.finite_number();
    // Grafts name their outputs; parts-mutations do from version 5.
    std::optional<JsonReader> outputs;
    if (g.breeding == neat::Breeding::graft)
      outputs = reader.field("outputs");
    else if (g.breeding == neat::Breeding::mutation && version_ >= 5)
      outputs = reader.optional_field("outputs");
    for (std::size_t i = 0; outputs && i < outputs->array_size(); ++i)
      g.outputs.push_back(outputs->element(i).unsigned_integer(1u << 30));
    const JsonReader dancers = reader.field("dancers");
    if (dancers.array_size() != neat::kPopulationSize) {
      dancers.fail("must list exactly " + std::to_string(neat::kPopulationSize) + " dancers");
    }
    std::array<bool, neat::kPopulationSize> in_full{};
    for (std::size_t s = 0; s < neat::kPopulationSize; ++s) {
      const JsonReader dancer = dancers.element(s);
      const JsonReader genome = dancer.field("genome");
      in_full[s] = !(version_ >= 2 && genome.optional_field("same_as"));
      g.dancers[s].genome = in_full[s] ? genome_in_full(genome) : referenced(genome);
      g.dancers[s].parents = slots_from_json(dancer.field("parents"));
    }
    generations_.push_back(std::move(g));
    in_full_.push_back(in_full);
  }

  std::vector<neat::Generation> take() && { return std::move(generations_); }

 private:
  // Version 1 held genomes as one object per gene, version 2 as tables; both
  // give the same Genome, so reading a version 1 file is its migration.
  neat::Genome genome_in_full(const JsonReader& reader) const {
    return version_ == 1 ? genome_from_json(reader) : genome_from_tables(reader);
  }

  neat::Genome referenced(const JsonReader& genome) const {
    const JsonReader same_as = genome.field("same_as");
    const JsonReader generation = same_as.field("generation");
    const auto g = static_cast<std::size_t>(generation.unsigned_integer(1u << 30));
    if (g >= generations_.size()) generation.fail("must be an earlier generation");
    const auto s =
        static_cast<std::size_t>(same_as.field("slot").unsigned_integer(neat::kPopulationSize - 1));
    if (!in_full_[g][s]) {
      same_as.fail("generation " + std::to_string(g) + ", slot " + std::to_string(s) +
                   " does not hold its genome in full (a reference must point at one that does)");
    }
    return generations_[g].dancers[s].genome;
  }

  int version_;
  std::vector<neat::Generation> generations_;
  std::vector<std::array<bool, neat::kPopulationSize>> in_full_;
};

}  // namespace

std::string format_population(const PopulationFile& file) {
  // The Population itself is valid by construction; only the parts beside it
  // are checked here (reparsing a large file to check it would double the cost).
  const auto& outputs = file.population.shape().outputs;
  if (file.channel_map.empty()) throw std::invalid_argument("the channel map name is empty");
  if (file.channel_map == motion::kDefaultChannelMapName && outputs != motion::kChannelCount) {
    throw std::invalid_argument(std::string(motion::kDefaultChannelMapName) + " needs " +
                                std::to_string(motion::kChannelCount) + " outputs");
  }
  if (file.population.shape().inputs != standard_input_count(file.population.kind())) {
    throw std::invalid_argument("the population's input count does not match its kind");
  }
  return population_text(file);
}

PopulationFile parse_population(std::string_view text, const std::filesystem::path& file) {
  const nlohmann::json document = parse_json(text, file);
  const JsonReader root(document, file);
  const int version = check_format(root, kPopulationFormat, kPopulationVersion);
  neat::PopulationState state;
  const InputsHeader inputs = read_inputs(root);
  state.kind = inputs.kind;
  state.shape.inputs = inputs.count;
  state.shape.outputs = static_cast<std::size_t>(root.field("outputs").unsigned_integer(1u << 20));
  const std::string channel_map = root.field("channel_map").string();
  if (channel_map.empty()) root.field("channel_map").fail("must not be empty");
  if (channel_map == motion::kDefaultChannelMapName &&
      state.shape.outputs != motion::kChannelCount) {
    root.field("outputs").fail(std::string(motion::kDefaultChannelMapName) + " drives " +
                               std::to_string(motion::kChannelCount) + " channels");
  }
  nlohmann::json hearing = root.field("hearing").object();
  const motion::Motion motion =
      version >= 3 ? motion_from_json(root.field("motion")) : legacy_motion();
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
      static_cast<neat::NodeId>(innovation.field("next_node_id").unsigned_integer(0xFFFFFFFFu));
  state.next_innovation = innovation.field("next_innovation").unsigned_integer();
  state.current = static_cast<std::size_t>(root.field("current_generation").unsigned_integer());

  const JsonReader generations = root.field("generations");
  GenerationsReader generations_reader(version);
  for (std::size_t g = 0; g < generations.array_size(); ++g) {
    generations_reader.read(generations.element(g));
  }
  state.generations = std::move(generations_reader).take();
  // The constructor checks the whole state (find_population_problem) and says
  // what is wrong; checking here as well would read every genome once more.
  std::optional<neat::Population> population;
  try {
    population.emplace(std::move(state));
  } catch (const std::invalid_argument& error) {
    throw InputError(file, error.what());
  }
  return PopulationFile{std::move(*population), channel_map, std::move(hearing), std::move(song),
                        motion};
}

PopulationFile read_population_file(const std::filesystem::path& file) {
  return parse_population(read_text_file(file), file);
}

void write_population_file(const std::filesystem::path& file, const PopulationFile& population) {
  write_file_atomically(file, format_population(population));
}

}  // namespace dancevo::formats
