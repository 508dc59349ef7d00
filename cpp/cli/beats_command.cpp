// dancevo beats SONG: where the beats fall, as the `musical` motion model times
// its moves by them (tracked for audio songs, the quarter-note grid for MIDI),
// optionally scored against a truth CSV's `beat` rows beside aubio's tracker.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>

#include "audio/onsets.hpp"
#include "cli/commands.hpp"
#include "cli/subprocess.hpp"
#include "common/atomic_file.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct BeatsOptions {
  std::filesystem::path song, csv, truth;
  double tolerance = 0.07;
};

double median_bpm(const std::vector<double>& beats) {
  if (beats.size() < 2) return 0.0;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < beats.size(); ++i) intervals.push_back(beats[i] - beats[i - 1]);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  return 60.0 / intervals[intervals.size() / 2];
}

void print_score(const std::string& who, const audio::OnsetScore& s) {
  std::printf(
      "%-22s precision %.3f  recall %.3f  F-measure %.3f  (%zu beats, %zu true, %zu matched)\n",
      who.c_str(), s.precision, s.recall, s.f_measure, s.detected, s.truth, s.matched);
}

void run(const BeatsOptions& o) {
  song::ListenOptions listen;
  const song::Heard heard = song::listen(o.song, listen);
  const auto& beats = heard.rhythm.beats;
  const char* source = heard.rhythm.beat_source == BeatSource::midi_grid ? "the MIDI grid"
                       : heard.rhythm.beat_source == BeatSource::tracked ? "tracked"
                                                                         : "none found";
  std::printf("%s: %zu beats (%s), median %.1f bpm, over %.1f s\n", o.song.string().c_str(),
              beats.size(), source, median_bpm(beats), heard.inputs.seconds());
  if (!o.csv.empty()) {
    std::ostringstream text;
    text << "beat,time_s\n";
    char line[64];
    for (std::size_t i = 0; i < beats.size(); ++i) {
      std::snprintf(line, sizeof(line), "%zu,%.6f\n", i, beats[i]);
      text << line;
    }
    write_file_atomically(o.csv, text.str());
  }
  if (o.truth.empty()) return;
  const auto truth = audio::read_truth_times(o.truth, "beat", 0.0);
  print_score("dancevo", audio::score_onsets(beats, truth, o.tolerance));
  if (song::is_midi_file(o.song)) return;
  if (!on_path("aubiotrack")) {
    std::printf("%-22s not installed (apt-get install aubio-tools)\n", "aubiotrack");
    return;
  }
  const auto printed = run_and_capture({"aubiotrack", "-i", o.song.string()});
  if (!printed) {
    std::printf("%-22s failed on this file\n", "aubiotrack");
    return;
  }
  print_score("aubiotrack (default)",
              audio::score_onsets(audio::parse_onset_lines(*printed), truth, o.tolerance));
}

}  // namespace

void add_beats_command(CLI::App& app) {
  auto options = std::make_shared<BeatsOptions>();
  CLI::App* command = app.add_subcommand("beats", "Where the beats fall (tracked or MIDI)");
  command->add_option("SONG", options->song, "A song: audio or MIDI")->required();
  command->add_option("--csv", options->csv, "Write beat,time_s rows");
  command->add_option("--truth", options->truth, "Score against a truth CSV's beat rows");
  command->add_option("--tolerance", options->tolerance, "Match window in seconds")
      ->capture_default_str();
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
