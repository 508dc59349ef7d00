// dancevo eval-onsets SONG TRUTH.csv: how well the pulses hear the drums,
// beside aubio's default onset detector on the same file.
#include <cstdio>
#include <iostream>
#include <memory>

#include "audio/onsets.hpp"
#include "audio/song_analysis.hpp"
#include "cli/commands.hpp"
#include "cli/hearing_options.hpp"
#include "cli/subprocess.hpp"

namespace dancevo::cli {

namespace {

struct EvalOptions {
  std::filesystem::path song, truth;
  HearingOptions hearing;
  double tolerance = 0.05;
  std::string kind = "drum";
};

void print_score(const std::string& who, const audio::OnsetScore& s) {
  std::printf(
      "%-22s precision %.3f  recall %.3f  F-measure %.3f  (%zu detected, %zu true, %zu matched)\n",
      who.c_str(), s.precision, s.recall, s.f_measure, s.detected, s.truth, s.matched);
}

void run(const EvalOptions& o) {
  const auto truth = audio::read_truth_times(o.truth, o.kind);
  const audio::HearingParams params = o.hearing.resolve();
  const auto analysis = audio::analyze_audio_file(o.song, params);
  const auto ours = audio::pick_onsets(analysis.pulses);
  std::printf("%s against the '%s' rows of %s, within %.0f ms:\n", o.song.string().c_str(),
              o.kind.c_str(), o.truth.string().c_str(), o.tolerance * 1000);
  print_score("dancevo (" + params.preset + ")", audio::score_onsets(ours, truth, o.tolerance));
  if (!on_path("aubioonset")) {
    std::printf("%-22s not installed (apt-get install aubio-tools)\n", "aubioonset");
    return;
  }
  const auto printed = run_and_capture({"aubioonset", "-i", o.song.string()});
  if (!printed) {
    std::printf("%-22s failed on this file\n", "aubioonset");
    return;
  }
  print_score("aubioonset (default)",
              audio::score_onsets(audio::parse_onset_lines(*printed), truth, o.tolerance));
}

}  // namespace

void add_eval_onsets_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command =
      app.add_subcommand("eval-onsets", "Score the pulses' onsets against known drum hits");
  command->add_option("SONG", options->song, "An audio file")->required();
  command->add_option("TRUTH", options->truth, "A truth CSV (time_s,tick,kind,value)")->required();
  command->add_option("--kind", options->kind, "Which truth rows are onsets")
      ->capture_default_str();
  command->add_option("--tolerance", options->tolerance, "Match window in seconds")
      ->capture_default_str();
  options->hearing.add_to(*command);
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
