// dancevo pulses SONG: what a dancer hears, as CSV and as the paper's Figure 2.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/figure2.hpp"
#include "cli/hearing_options.hpp"
#include "cli/matrix_csv.hpp"
#include "song/song.hpp"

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
  song::ListenOptions listen;
  listen.hearing = o.hearing.resolve();
  listen.keep_traces = o.png.has_value();
  const song::Heard heard = song::listen(o.song, listen);
  const InputMatrix& inputs = heard.inputs;
  const Stretch stretch = stretch_of(inputs, o.from, o.to);
  if (o.csv)
    write_csv(*o.csv, CsvTable<float>{inputs.names, inputs.values, inputs.step_seconds,
                                      stretch.first_step, stretch.end_step});
  const bool midi = inputs.kind == InputKind::midi;
  if (o.png)
    write_figure2_png(*o.png, inputs, heard.traces, listen.hearing.beta, stretch,
                      o.song.filename().string() +
                          (midi ? " - MIDI inputs" : " - hearing '" + listen.hearing.preset + "'"));
  std::cout << o.song.string() << ": " << heard.description << "; " << inputs.steps()
            << " steps of " << inputs.step_seconds << " s x " << inputs.channels() << " inputs"
            << (midi ? "" : " (preset " + listen.hearing.preset + ")") << "\n";
}

}  // namespace

void add_pulses_command(CLI::App& app) {
  auto options = std::make_shared<PulsesOptions>();
  CLI::App* command = app.add_subcommand("pulses", "Analyse a song into the network's inputs");
  command->add_option("SONG", options->song, "A song: audio (WAV, FLAC, OGG, MP3) or MIDI")
      ->required();
  command->add_option("--csv", options->csv, "Write the inputs as CSV: time, then one column each");
  command->add_option("--png", options->png, "Draw the paper's Figure 2 for the stretch");
  command->add_option("--from", options->from, "Start of the stretch, in seconds");
  command->add_option("--to", options->to, "End of the stretch, in seconds");
  options->hearing.add_to(*command);
  command->callback([options] { run(*options); });
}

}  // namespace dancevo::cli
