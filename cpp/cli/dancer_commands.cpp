// dancevo dancer extract and dancevo dance: one dancer out of a population,
// and its dance to a song as joint angles for a pipeline (over cpp/breeding:
// the dancer must be one of the humanoid body and hear the song's kind).
#include <iostream>
#include <memory>
#include <optional>
#include <span>

#include "breeding/dancers.hpp"
#include "breeding/fits.hpp"
#include "cli/commands.hpp"
#include "cli/matrix_csv.hpp"
#include "common/json_reader.hpp"
#include "dance/choreographer.hpp"
#include "figures/dance_figure.hpp"
#include "figures/stretch.hpp"
#include "formats/dancer_file.hpp"
#include "formats/population_file.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "song/hearing_json.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct ExtractOptions {
  std::filesystem::path input, output;
  std::size_t pick = 0;
  std::string name;
};

struct DanceOptions {
  std::filesystem::path dancer, song, csv, png;
  std::optional<double> from, to;
  double fps = 30;
};

void run_extract(const ExtractOptions& o) {
  const auto file = formats::read_population_file(o.input);
  const std::string name = o.name.empty() ? "Dancer " + std::to_string(o.pick) : o.name;
  formats::write_dancer_file(o.output, breeding::dancer_file_of(file, o.pick - 1, name));
  std::cout << o.output.string() << ": dancer " << o.pick << " of generation "
            << file.population.current_index() << " as '" << name << "'\n";
}

void run_dance(const DanceOptions& o) {
  const std::string text = read_text_file(o.dancer);
  const auto dancer = breeding::read_dancer({text, o.dancer});
  song::ListenOptions listen;
  if (dancer.kind == InputKind::audio)
    listen.hearing = song::hearing_from_json(dancer.hearing, o.dancer);
  const song::Heard heard = song::listen(o.song, listen);
  breeding::check_fits(dancer, o.dancer, breeding::song_of_kind(heard.inputs.kind, o.song));
  dance::Choreographer choreographer(motion::humanoid_34());
  if (o.csv.empty() && o.png.empty())
    throw std::invalid_argument("nothing to write: give --csv, --png or both");
  // The dancer moves as its file says (files before the motion field: paper).
  const auto performance =
      choreographer.perform(dancer.genome, heard.inputs, heard.rhythm, dancer.motion, o.fps);
  if (!o.png.empty()) {
    const figures::DancerTrace trace{
        dancer.metadata.name.empty() ? o.dancer.filename().string() : dancer.metadata.name,
        &performance};
    figures::write_dance_figure_png(
        o.png, heard.rhythm, std::span(&trace, 1), figures::stretch_of(heard.inputs, o.from, o.to),
        trace.name + " dancing to " + o.song.filename().string() + " (" +
            std::string(motion::motion_model_name(dancer.motion.model)) + " motion)");
    std::cout << o.png.string() << ": how the dancer moves with the song\n";
  }
  if (o.csv.empty()) return;
  std::vector<std::string> names;
  for (const auto& channel : choreographer.channel_map().channels) names.push_back(channel.name);
  write_csv(o.csv,
            CsvTable<double>{names, performance.degrees, 1.0 / o.fps, 0, performance.frames, 8});
  std::cout << o.csv.string() << ": " << performance.frames << " frames at " << o.fps << " fps, "
            << names.size() << " joint angles in degrees ("
            << motion::motion_model_name(dancer.motion.model) << " motion)\n";
}

}  // namespace

void add_dancer_commands(CLI::App& app) {
  CLI::App* dancer = app.add_subcommand("dancer", "Take dancers out of populations");
  dancer->require_subcommand(1);
  auto extracted = std::make_shared<ExtractOptions>();
  CLI::App* extract =
      dancer->add_subcommand("extract", "Save one dancer of the current generation");
  extract->add_option("POPULATION", extracted->input, "The population file")->required();
  extract->add_option("--pick", extracted->pick, "The dancer, 1 to 5")
      ->required()
      ->check(CLI::Range(1, 5));
  extract->add_option("--name", extracted->name, "A name for the dancer");
  extract->add_option("-o,--output", extracted->output, "The dancer file to write")->required();
  extract->callback([extracted] { run_extract(*extracted); });

  auto danced = std::make_shared<DanceOptions>();
  CLI::App* dance = app.add_subcommand("dance", "A dancer's joint angles over a song, as CSV");
  dance->add_option("DANCER", danced->dancer, "A dancer file")->required();
  dance->add_option("SONG", danced->song, "A song: audio or MIDI, as the dancer hears")->required();
  dance->add_option("--fps", danced->fps, "Frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  dance->add_option(
      "--csv", danced->csv,
      "Write time, then the " + std::to_string(motion::kChannelCount) + " channels in degrees");
  dance->add_option("--png", danced->png,
                    "Draw how the dancer moves with the song (loudness, beats, joint speed)");
  dance->add_option("--from", danced->from, "Start of the picture's stretch, in seconds");
  dance->add_option("--to", danced->to, "End of the picture's stretch, in seconds");
  dance->callback([danced] { run_dance(*danced); });
}

}  // namespace dancevo::cli
