# Tests of cpp/measure/.
dancevo_test(measure_tests LIBRARIES dancevo_measure dancevo_formats SOURCES
  dance_figures_test.cpp
  clips_test.cpp
  mutation_distance_test.cpp)
# On the songs of ../shared/media, through the song and breeding layers.
dancevo_test(measure_calibration_tests LIBRARIES dancevo_measure dancevo_breeding dancevo_song
  SOURCES mutation_calibration_test.cpp)
