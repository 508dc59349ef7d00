# Tests of cpp/neat/.
dancevo_test(neat_tests LIBRARIES dancevo_neat SOURCES
  random_test.cpp
  parameters_test.cpp
  genome_test.cpp
  mutation_test.cpp
  crossover_test.cpp
  network_test.cpp
  population_test.cpp
  graft_test.cpp
)
