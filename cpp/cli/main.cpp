// dancevo: the core's command line, for scripts and pipelines.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Dance Evolution: breed dancers to music (command-line tools of the core)",
               "dancevo"};
  app.require_subcommand(1);
  dancevo::cli::add_pulses_command(app);
  dancevo::cli::add_eval_onsets_command(app);
  dancevo::cli::add_beats_command(app);
  dancevo::cli::add_eval_dance_command(app);
  dancevo::cli::add_eval_mutation_command(app);
  dancevo::cli::add_population_commands(app);
  dancevo::cli::add_dancer_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "dancevo: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
