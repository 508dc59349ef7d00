// dancevo eval-dance DANCER.json|POPULATION.json SONG: the figures of
// measure/dance_figures.hpp for each dancer (and the variety of a population),
// so that anyone can check what we claim about how dancers follow the music.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "audio/onsets.hpp"
#include "cli/commands.hpp"
#include "cli/motion_options.hpp"
#include "cli/song_for_file.hpp"
#include "common/errors.hpp"
#include "common/json_reader.hpp"
#include "dance/choreographer.hpp"
#include "formats/dancer_file.hpp"
#include "formats/population_file.hpp"
#include "measure/dance_figures.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "song/hearing_json.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct EvalDanceOptions {
  std::filesystem::path dancers, song, truth;
  MotionOptions motion;
  std::optional<double> silence_at;
  double silence_seconds = 20.0;
  double fps = 30.0;
  bool json = false;
};

// The dancers of a dancer or population file, with what they hear and how they move.
struct Cast {
  InputKind kind = InputKind::audio;
  nlohmann::json hearing;
  std::vector<neat::Genome> genomes;
  std::vector<std::string> names;
  motion::Motion motion;
};

Cast read_cast(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  const auto document = parse_json(text, path);
  Cast cast;
  if (document.is_object() && document.value("format", "") == "dance-evolution/population") {
    const auto file = formats::parse_population(text, path);
    cast.kind = file.population.kind();
    cast.hearing = file.hearing;
    cast.motion = file.motion;
    for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
      cast.genomes.push_back(file.population.dancer(slot).genome);
      cast.names.push_back("dancer " + std::to_string(slot + 1));
    }
  } else {
    const auto dancer = formats::parse_dancer(text, path);
    cast.kind = dancer.kind;
    cast.hearing = dancer.hearing;
    cast.motion = dancer.motion;
    cast.genomes.push_back(dancer.genome);
    cast.names.push_back(dancer.metadata.name.empty() ? path.filename().string()
                                                      : dancer.metadata.name);
  }
  return cast;
}

// Truth beats moved as the spliced silence moves the song.
std::vector<double> truth_beats(const EvalDanceOptions& o) {
  std::vector<double> beats = audio::read_truth_times(o.truth, "beat", 0.0);
  if (o.silence_at)
    for (double& b : beats)
      if (b >= *o.silence_at) b += o.silence_seconds;
  return beats;
}

nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

void run(const EvalDanceOptions& o) {
  Cast cast = read_cast(o.dancers);
  cast.motion = o.motion.resolve(cast.motion);
  song::ListenOptions listen;
  if (o.silence_at) listen.silence = audio::SilenceSplice{*o.silence_at, o.silence_seconds};
  const song::Heard heard = hear_for_file(o.dancers, cast.kind, cast.hearing, o.song, listen);
  const std::vector<double> beats = o.truth.empty() ? heard.rhythm.beats : truth_beats(o);
  const char* beat_source = !o.truth.empty()                                    ? "truth"
                            : heard.rhythm.beat_source == BeatSource::midi_grid ? "midi grid"
                                                                                : "tracker";

  dance::Choreographer choreographer(motion::humanoid_34());
  std::vector<motion::Performance> performances;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t d = 0; d < cast.genomes.size(); ++d) {
    performances.push_back(
        choreographer.perform(cast.genomes[d], heard.inputs, heard.rhythm, cast.motion, o.fps));
    const auto f = measure::dance_figures(performances.back(), heard.rhythm, beats);
    nlohmann::json profile = nlohmann::json::array();
    for (double v : f.beat.profile) profile.push_back(number(v));
    rows.push_back({{"dancer", cast.names[d]},
                    {"silence_ratio", number(f.silence_ratio)},
                    {"loudness_r", number(f.loudness_r)},
                    {"beat_modulation", number(f.beat.modulation)},
                    {"beat_control", number(f.beat_control)},
                    {"mean_speed", number(f.mean_speed)},
                    {"beat_profile", profile}});
  }
  const double variety = measure::variety(performances);
  const auto silent = measure::silent_stretches(heard.rhythm);
  if (o.json) {
    nlohmann::json out = {{"song", o.song.string()},
                          {"dancers_file", o.dancers.string()},
                          {"motion", std::string(motion::motion_model_name(cast.motion.model))},
                          {"beats", beats.size()},
                          {"beat_source", beat_source},
                          {"silent_seconds", 0.0},
                          {"dancers", rows},
                          {"variety", number(variety)}};
    double seconds = 0.0;
    for (const auto& s : silent) seconds += s.to - s.from;
    out["silent_seconds"] = seconds;
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%s dancing to %s, motion %s, %zu beats (%s), %zu silent stretch(es)\n",
              o.dancers.string().c_str(), o.song.string().c_str(),
              std::string(motion::motion_model_name(cast.motion.model)).c_str(), beats.size(),
              beat_source, silent.size());
  std::printf("%-16s %8s %8s %8s %8s %10s\n", "dancer", "silence", "loud r", "beat", "control",
              "deg/s");
  for (const auto& row : rows) {
    const auto show = [](const nlohmann::json& v) {
      char text[32];
      if (v.is_null()) return std::string("     n/a");
      std::snprintf(text, sizeof(text), "%8.3f", v.get<double>());
      return std::string(text);
    };
    std::printf("%-16s %s %s %s %s %10.1f\n", row["dancer"].get<std::string>().c_str(),
                show(row["silence_ratio"]).c_str(), show(row["loudness_r"]).c_str(),
                show(row["beat_modulation"]).c_str(), show(row["beat_control"]).c_str(),
                row["mean_speed"].is_null() ? 0.0 : row["mean_speed"].get<double>());
  }
  if (std::isfinite(variety)) std::printf("variety %.1f degrees (median over pairs)\n", variety);
}

}  // namespace

void add_eval_dance_command(CLI::App& app) {
  auto options = std::make_shared<EvalDanceOptions>();
  CLI::App* command =
      app.add_subcommand("eval-dance", "How dancers follow a song: silence, loudness, beat");
  command->add_option("DANCERS", options->dancers, "A dancer or population file")->required();
  command->add_option("SONG", options->song, "A song: audio or MIDI, as the dancers hear")
      ->required();
  command->add_option("--truth", options->truth, "Fold over a truth CSV's beat rows");
  options->motion.add_to(*command, "default: as the file says");
  command->add_option("--silence-at", options->silence_at,
                      "Splice digital silence into the song at this second (audio only)");
  command->add_option("--silence-seconds", options->silence_seconds, "How long the silence is")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  command->add_option("--fps", options->fps, "Frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  command->add_flag("--json", options->json, "Print the figures as JSON");
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
