#include "formats/dancer_file.hpp"

#include <stdexcept>
#include <utility>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/json_reader.hpp"
#include "formats/file_header.hpp"
#include "formats/genome_json.hpp"
#include "formats/input_kinds.hpp"
#include "formats/json_writer.hpp"
#include "formats/motion_json.hpp"
#include "formats/slot_json.hpp"
#include "formats/timestamp.hpp"
#include "motion/channel_map.hpp"

namespace dancevo::formats {

namespace {

nlohmann::ordered_json dancer_to_json(const DancerFile& d) {
  return {
      {"format", kDancerFormat},
      {"version", kDancerVersion},
      {"inputs", inputs_to_json(d.kind, d.genome.count(neat::NodeKind::input))},
      {"hearing", opaque_object(d.hearing, "hearing")},
      {"genome", genome_to_json(d.genome)},
      {"channel_map", d.channel_map},
      {"motion", motion_to_json(d.motion)},
      {"metadata",
       {{"name", d.metadata.name},
        {"created", d.metadata.created},
        {"parents", slots_to_json(d.metadata.parents)}}},
  };
}

// Checks the genome against the header and the channel map.
void check_genome_fits(const JsonReader& root, const neat::Genome& genome, std::size_t input_count,
                       const std::string& channel_map) {
  const neat::GenomeShape shape = genome.shape();
  if (shape.inputs != input_count) {
    root.field("genome").fail("has " + std::to_string(shape.inputs) +
                              " input nodes but inputs.count is " + std::to_string(input_count));
  }
  if (channel_map.empty()) root.field("channel_map").fail("must not be empty");
  if (channel_map == motion::kDefaultChannelMapName && shape.outputs != motion::kChannelCount) {
    root.field("genome").fail("has " + std::to_string(shape.outputs) + " output nodes but " +
                              std::string(motion::kDefaultChannelMapName) + " drives " +
                              std::to_string(motion::kChannelCount) + " channels");
  }
}

}  // namespace

std::string format_dancer(const DancerFile& dancer) {
  if (const auto problem = neat::find_genome_problem(dancer.genome)) {
    throw std::invalid_argument("cannot save the dancer: " + *problem);
  }
  const std::string text = format_json_document(dancer_to_json(dancer));
  try {
    parse_dancer(text, "<dancer being saved>");
  } catch (const InputError& error) {
    throw std::invalid_argument(std::string("cannot save the dancer: ") + error.problem());
  }
  return text;
}

DancerFile parse_dancer(std::string_view text, const std::filesystem::path& file) {
  const nlohmann::json document = parse_json(text, file);
  const JsonReader root(document, file);
  const int version = check_format(root, kDancerFormat, kDancerVersion);
  DancerFile dancer;
  const InputsHeader inputs = read_inputs(root);
  dancer.kind = inputs.kind;
  const JsonReader hearing = root.field("hearing");
  dancer.hearing = hearing.object();
  dancer.genome = genome_from_json(root.field("genome"));
  dancer.channel_map = root.field("channel_map").string();
  check_genome_fits(root, dancer.genome, inputs.count, dancer.channel_map);
  dancer.motion = version >= 2 ? motion_from_json(root.field("motion")) : legacy_motion();
  const JsonReader metadata = root.field("metadata");
  dancer.metadata.name = metadata.field("name").string();
  const JsonReader created = metadata.field("created");
  dancer.metadata.created = created.string();
  if (!is_utc_timestamp(dancer.metadata.created)) {
    created.fail("must be an ISO 8601 UTC time such as 2025-01-31T14:05:09Z");
  }
  dancer.metadata.parents = slots_from_json(metadata.field("parents"));
  return dancer;
}

DancerFile read_dancer_file(const std::filesystem::path& file) {
  return parse_dancer(read_text_file(file), file);
}

void write_dancer_file(const std::filesystem::path& file, const DancerFile& dancer) {
  write_file_atomically(file, format_dancer(dancer));
}

DancerFile extract_dancer(const neat::Population& population, std::size_t slot, std::string name,
                          nlohmann::json hearing, const motion::Motion& motion) {
  const neat::Dancer& source = population.dancer(slot);
  DancerFile dancer;
  dancer.kind = population.kind();
  dancer.hearing = std::move(hearing);
  dancer.genome = source.genome;
  dancer.motion = motion;
  dancer.metadata = {std::move(name), utc_timestamp_now(), source.parents};
  return dancer;
}

}  // namespace dancevo::formats
