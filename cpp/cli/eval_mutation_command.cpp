// dancevo eval-mutation POPULATION.json SONG: the clip measure of
// measure/mutation_distance.hpp at one or more powers, so that anyone can check
// what the mutation power slider means (NEAT.md, "Mutation power").
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "breeding/variants.hpp"
#include "cli/commands.hpp"
#include "cli/motion_options.hpp"
#include "cli/song_for_file.hpp"
#include "common/errors.hpp"
#include "formats/population_file.hpp"
#include "measure/clips.hpp"
#include "measure/mutation_distance.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct EvalMutationOptions {
  std::filesystem::path population, song;
  std::vector<double> powers{0.1, 0.25, 0.5, 0.75, 1.0};
  MotionOptions motion;
  measure::MutationMeasureOptions measure;
  bool json = false;
  bool plain_only = false;
  std::optional<std::string> regions;  // on or off
  breeding::VariantOptions variants;
};

nlohmann::json finite(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

void run(EvalMutationOptions o) {
  if (o.regions) o.variants.regions = *o.regions == "on";
  const auto file = formats::read_population_file(o.population);
  const motion::Motion motion = o.motion.resolve(file.motion);
  const song::Heard heard =
      hear_for_file(o.population, file.population.kind(), file.hearing, o.song);
  std::vector<measure::Clip> clips;
  try {
    clips = measure::cut_clips(heard.inputs, heard.rhythm);
  } catch (const std::invalid_argument& error) {
    throw InputError(o.song, error.what());
  }
  // Each power twice: plain mutants, and the four a click shows (variants.hpp).
  struct Row {
    measure::MutationMeasure plain, shown;
  };
  measure::MutationMeasureOptions shown_options = o.measure;
  shown_options.breed = [&clips, &motion, &o](neat::Population& p, std::size_t pick,
                                              double power) -> const neat::Generation& {
    return breeding::mutate_worth_looking(p, pick, power, {}, clips, motion, o.variants);
  };
  std::vector<Row> rows;
  for (const double power : o.powers) {
    Row row{measure::measure_mutation(file.population, clips, motion, power, o.measure), {}};
    if (!o.plain_only)
      row.shown = measure::measure_mutation(file.population, clips, motion, power, shown_options);
    rows.push_back(row);
  }

  const std::string model(motion::motion_model_name(motion.model));
  if (o.json) {
    nlohmann::json out = {{"population", o.population.string()},
                          {"song", o.song.string()},
                          {"motion", model},
                          {"clips", clips.size()},
                          {"clip_seconds", measure::kClipSeconds},
                          {"powers", nlohmann::json::array()}};
    for (const auto& [r, shown] : rows) {
      nlohmann::json power = {{"power", r.power},
                              {"ratio", finite(r.ratio)},
                              {"variant_degrees", r.variant_difference},
                              {"sibling_degrees", r.sibling_difference},
                              {"unrelated_degrees", r.unrelated_difference},
                              {"variants", r.variants},
                              {"unrelated_pairs", r.unrelated_pairs}};
      if (!o.plain_only)
        power["shown"] = {
            {"ratio", finite(shown.ratio)},
            {"variant_degrees", shown.variant_difference},
            {"sibling_degrees", shown.sibling_difference},
            {"sibling_gain", finite(shown.sibling_difference / r.sibling_difference)}};
      out["powers"].push_back(power);
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%s dancing %zu clips of %.0f s of %s, motion %s\n", o.population.string().c_str(),
              clips.size(), measure::kClipSeconds, o.song.string().c_str(), model.c_str());
  std::printf("%6s %8s %12s %12s %12s", "power", "ratio", "variant deg", "sibling deg",
              "unrelated deg");
  if (!o.plain_only)
    std::printf(" | %8s %12s %12s %6s", "shown", "variant deg", "sibling deg", "gain");
  std::printf("\n");
  for (const auto& [r, shown] : rows) {
    std::printf("%6.2f %8.3f %12.2f %12.2f %12.2f", r.power, r.ratio, r.variant_difference,
                r.sibling_difference, r.unrelated_difference);
    if (!o.plain_only)
      std::printf(" | %8.3f %12.2f %12.2f %6.2f", shown.ratio, shown.variant_difference,
                  shown.sibling_difference, shown.sibling_difference / r.sibling_difference);
    std::printf("\n");
  }
  std::printf(
      "ratio: variant vs parent over unrelated dancers (%zu variants, %zu pairs); sibling: "
      "the four variants of a click against each other\n",
      rows.front().plain.variants, rows.front().plain.unrelated_pairs);
  if (!o.plain_only)
    std::printf(
        "shown: the four of %zu candidates a click shows (--plain: plain mutants only); "
        "gain: shown sibling / plain sibling\n",
        breeding::VariantOptions{}.candidates);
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
  command
      ->add_option("--candidates", options->variants.candidates,
                   "Candidates a click draws to show four (to try other choices)")
      ->capture_default_str()
      ->check(CLI::Range(4, 1000));
  command
      ->add_option("--reach", options->variants.reach_quantile,
                   "Quantile of the candidates' distances to the parent beyond which none is shown "
                   "(default: 1 for musical dancers, 0.7 for paper ones)")
      ->check(CLI::Range(0.0, 1.0));
  command
      ->add_option("--regions", options->regions,
                   "Whether a whole-body click also draws candidates of one region: on or off "
                   "(default: on for musical dancers, off for paper ones)")
      ->check(CLI::IsMember({"on", "off"}));
  command->add_flag("--plain", options->plain_only,
                    "Measure plain mutants only, not also the four a click shows");
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
