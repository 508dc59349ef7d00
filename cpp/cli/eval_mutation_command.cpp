// dancevo eval-mutation POPULATION.json SONG: the clip measure of
// measure/mutation_distance.hpp at one or more powers, so that anyone can check
// what the mutation power slider means (NEAT.md, "Mutation power").
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/motion_options.hpp"
#include "common/errors.hpp"
#include "formats/population_file.hpp"
#include "measure/clips.hpp"
#include "measure/mutation_distance.hpp"
#include "song/hearing_json.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct EvalMutationOptions {
  std::filesystem::path population, song;
  std::vector<double> powers{0.1, 0.25, 0.5, 0.75, 1.0};
  MotionOptions motion;
  measure::MutationMeasureOptions measure;
  bool json = false;
};

void run(const EvalMutationOptions& o) {
  const auto file = formats::read_population_file(o.population);
  const motion::Motion motion = o.motion.resolve(file.motion);
  song::ListenOptions listen;
  if (file.population.kind() == InputKind::audio)
    listen.hearing = song::hearing_from_json(file.hearing, o.population);
  const song::Heard heard = song::listen(o.song, listen);
  if (heard.inputs.kind != file.population.kind())
    throw InputError(
        o.population,
        "this population hears " +
            std::string(file.population.kind() == InputKind::audio ? "audio" : "MIDI") +
            " songs, but " + o.song.string() + " is not one");
  std::vector<measure::Clip> clips;
  try {
    clips = measure::cut_clips(heard.inputs, heard.rhythm);
  } catch (const std::invalid_argument& error) {
    throw InputError(o.song, error.what());
  }
  std::vector<measure::MutationMeasure> rows;
  for (const double power : o.powers)
    rows.push_back(measure::measure_mutation(file.population, clips, motion, power, o.measure));

  const std::string model(motion::motion_model_name(motion.model));
  if (o.json) {
    nlohmann::json out = {{"population", o.population.string()},
                          {"song", o.song.string()},
                          {"motion", model},
                          {"clips", clips.size()},
                          {"clip_seconds", measure::kClipSeconds},
                          {"powers", nlohmann::json::array()}};
    for (const auto& r : rows)
      out["powers"].push_back(
          {{"power", r.power},
           {"ratio", std::isfinite(r.ratio) ? nlohmann::json(r.ratio) : nlohmann::json(nullptr)},
           {"variant_degrees", r.variant_difference},
           {"unrelated_degrees", r.unrelated_difference},
           {"variants", r.variants},
           {"unrelated_pairs", r.unrelated_pairs}});
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%s dancing %zu clips of %.0f s of %s, motion %s\n", o.population.string().c_str(),
              clips.size(), measure::kClipSeconds, o.song.string().c_str(), model.c_str());
  std::printf("%6s %8s %12s %12s\n", "power", "ratio", "variant deg", "unrelated deg");
  for (const auto& r : rows)
    std::printf("%6.2f %8.3f %12.2f %12.2f\n", r.power, r.ratio, r.variant_difference,
                r.unrelated_difference);
  std::printf("ratio: variant vs parent over unrelated dancers (%zu variants, %zu pairs)\n",
              rows.front().variants, rows.front().unrelated_pairs);
}

}  // namespace

void add_eval_mutation_command(CLI::App& app) {
  auto options = std::make_shared<EvalMutationOptions>();
  CLI::App* command = app.add_subcommand(
      "eval-mutation", "How far mutants move from their parent, against unrelated dancers");
  command->add_option("POPULATION", options->population, "A population file")->required();
  command->add_option("SONG", options->song, "A song the population hears")->required();
  command->add_option("--power", options->powers, "Mutation powers to measure, 0 to 1")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  options->motion.add_to(*command, "default: as the file says");
  command->add_option("--rounds", options->measure.rounds, "Mutations of every dancer per power")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  command
      ->add_option("--unrelated", options->measure.unrelated_dancers,
                   "Fresh random dancers for the baseline")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  command->add_option("--seed", options->measure.unrelated_seed, "Seed of the unrelated dancers")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print the figures as JSON");
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
