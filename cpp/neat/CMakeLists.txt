# NEAT: genomes, mutation, crossover, speciation, networks, populations and
# their files (see NEAT.md and FILE_FORMATS.md).
dancevo_library(neat
  random.cpp
  portable_math.cpp
  genome.cpp
  innovation_history.cpp
  parameters.cpp
  mutation.cpp
  crossover.cpp
  compatibility.cpp
  speciation.cpp
  network.cpp
  population.cpp
  json_reader.cpp
  json_writer.cpp
  input_kinds.cpp
  timestamp.cpp
  file_header.cpp
  genome_json.cpp
  genome_table_json.cpp
  parameters_json.cpp
  slot_json.cpp
  dancer_file.cpp
  population_file.cpp
)
target_link_libraries(dancevo_neat PUBLIC dancevo_common nlohmann_json::nlohmann_json)
# Same seed, same dancers on every machine: no fused multiply-add contraction
# (clang contracts by default; GCC does in GNU mode), so every float and double
# operation rounds as written.
target_compile_options(dancevo_neat PRIVATE -ffp-contract=off)
