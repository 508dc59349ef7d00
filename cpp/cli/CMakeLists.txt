# The `dancevo` command line. The commands' pieces live in a library so that
# tests can call them without spawning the program.
dancevo_library(cli_commands
  hearing_options.cpp
  motion_options.cpp
  matrix_csv.cpp
  subprocess.cpp
  pulses_command.cpp
  eval_onsets_command.cpp
  beats_command.cpp
  eval_dance_command.cpp
  eval_mutation_command.cpp
  song_for_file.cpp
  population_commands.cpp
  dancer_commands.cpp)
target_link_libraries(dancevo_cli_commands PUBLIC dancevo_core CLI11::CLI11)

add_executable(dancevo main.cpp)
target_link_libraries(dancevo PRIVATE dancevo_cli_commands dancevo_warnings)
