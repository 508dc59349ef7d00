# NEAT: genomes, mutation, crossover, speciation, networks and the population
# of five (see NEAT.md). Their files are cpp/formats.
dancevo_library(neat
  random.cpp
  portable_math.cpp
  genome.cpp
  innovation_history.cpp
  parameters.cpp
  mutation.cpp
  mutation_scope.cpp
  graft.cpp
  crossover.cpp
  compatibility.cpp
  speciation.cpp
  network.cpp
  population.cpp
)
target_link_libraries(dancevo_neat PUBLIC dancevo_common)
# Same seed, same dancers on every machine: no fused multiply-add contraction
# (clang contracts by default; GCC does in GNU mode), so every float and double
# operation rounds as written.
target_compile_options(dancevo_neat PRIVATE -ffp-contract=off)
