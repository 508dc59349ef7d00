#pragma once
// Each `dancevo` subcommand registers itself on the app; its callback does the work
// and throws on failure (main turns that into a message on stderr and exit code 1).
#include <CLI/CLI.hpp>

namespace dancevo::cli {

void add_pulses_command(CLI::App& app);
void add_eval_onsets_command(CLI::App& app);
void add_beats_command(CLI::App& app);
void add_eval_dance_command(CLI::App& app);
void add_eval_mutation_command(CLI::App& app);
void add_population_commands(CLI::App& app);
void add_dancer_commands(CLI::App& app);

}  // namespace dancevo::cli
