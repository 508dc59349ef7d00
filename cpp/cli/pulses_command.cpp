// dancevo pulses SONG: what a dancer hears, as CSV and as the paper's Figure 2.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "audio/song_analysis.hpp"
#include "cli/commands.hpp"
#include "cli/figure2.hpp"
#include "cli/hearing_options.hpp"
#include "cli/matrix_csv.hpp"

namespace dancevo::cli {

namespace {

struct PulsesOptions {
  std::filesystem::path song;
  std::optional<std::filesystem::path> csv, png;
  std::optional<double> from, to;
  HearingOptions hearing;
};

Stretch stretch_of(const InputMatrix& pulses, std::optional<double> from,
                   std::optional<double> to) {
  const auto step_at = [&](double seconds) {
    return static_cast<std::size_t>(std::max(0.0, std::floor(seconds / pulses.step_seconds)));
  };
  Stretch s{from ? std::min(step_at(*from), pulses.steps()) : 0,
            to ? std::min(step_at(*to), pulses.steps()) : pulses.steps()};
  if (s.end_step <= s.first_step)
    throw std::invalid_argument("--from must come before --to, inside the song (" +
                                std::to_string(pulses.seconds()) + " s long)");
  return s;
}

void run(const PulsesOptions& o) {
  const audio::HearingParams params = o.hearing.resolve();
  const auto analysis = audio::analyze_audio_file(o.song, params, {}, o.png.has_value());
  const InputMatrix& pulses = analysis.pulses;
  const Stretch stretch = stretch_of(pulses, o.from, o.to);
  if (o.csv)
    write_csv(*o.csv, {pulses.names, pulses.values, pulses.step_seconds, stretch.first_step,
                       stretch.end_step});
  if (o.png)
    write_figure2_png(*o.png, pulses, analysis.traces, params.beta, stretch,
                      o.song.filename().string() + " - hearing '" + params.preset + "'");
  std::cout << o.song.string() << ": " << analysis.source_format << ", "
            << analysis.source_sample_rate << " Hz, " << analysis.source_channels << " channel(s), "
            << pulses.seconds() << " s; " << pulses.steps() << " steps of " << pulses.step_seconds
            << " s x " << pulses.channels() << " inputs (preset " << params.preset << ")\n";
}

}  // namespace

void add_pulses_command(CLI::App& app) {
  auto options = std::make_shared<PulsesOptions>();
  CLI::App* command = app.add_subcommand("pulses", "Analyse a song into the network's inputs");
  command->add_option("SONG", options->song, "An audio file (WAV, FLAC, OGG, MP3)")->required();
  command->add_option("--csv", options->csv, "Write the inputs as CSV: time, then one column each");
  command->add_option("--png", options->png, "Draw the paper's Figure 2 for the stretch");
  command->add_option("--from", options->from, "Start of the stretch, in seconds");
  command->add_option("--to", options->to, "End of the stretch, in seconds");
  options->hearing.add_to(*command);
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
