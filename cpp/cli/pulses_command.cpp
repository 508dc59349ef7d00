// dancevo pulses SONG: what a dancer hears, as CSV and as the paper's Figure 2.
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/hearing_options.hpp"
#include "cli/matrix_csv.hpp"
#include "figures/figure2.hpp"
#include "figures/stretch.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

namespace {

struct PulsesOptions {
  std::filesystem::path song;
  std::optional<std::filesystem::path> csv, png;
  std::optional<double> from, to;
  HearingOptions hearing;
};

void run(const PulsesOptions& o) {
  song::ListenOptions listen;
  listen.hearing = o.hearing.resolve();
  listen.keep_traces = o.png.has_value();
  const song::Heard heard = song::listen(o.song, listen);
  const InputMatrix& inputs = heard.inputs;
  const figures::Stretch stretch = figures::stretch_of(inputs, o.from, o.to);
  if (o.csv)
    write_csv(*o.csv, CsvTable<float>{inputs.names, inputs.values, inputs.step_seconds,
                                      stretch.first_step, stretch.end_step});
  const bool midi = inputs.kind == InputKind::midi;
  if (o.png)
    figures::write_figure2_png(
        *o.png, inputs, heard.traces, listen.hearing.beta, stretch,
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
