# Tests of cpp/cli/: the dancevo command run as a separate process.
dancevo_test(cli_tests LIBRARIES dancevo_cli_commands
  SOURCES dancevo_command_test.cpp eval_dance_command_test.cpp eval_mutation_command_test.cpp
          output_paths_test.cpp population_command_test.cpp)
target_compile_definitions(cli_tests PRIVATE DANCEVO_BINARY="$<TARGET_FILE:dancevo>")
add_dependencies(cli_tests dancevo)
