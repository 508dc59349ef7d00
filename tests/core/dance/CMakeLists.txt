# Tests of cpp/dance/: dancers and songs to joint angles, with either motion model.
dancevo_test(dance_tests LIBRARIES dancevo_dance dancevo_song dancevo_measure dancevo_formats
  SOURCES choreographer_test.cpp musical_dance_test.cpp parts_mutation_test.cpp
  same_on_every_processor_test.cpp)
