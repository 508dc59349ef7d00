# Tests of cpp/midi/.
dancevo_test(midi_tests
  LIBRARIES dancevo_midi
  SOURCES
    smf_builder.cpp
    smf_reader_test.cpp
    smf_errors_test.cpp
    metre_grid_test.cpp
    midi_features_test.cpp
    shared_media_test.cpp
    midi_rhythm_test.cpp)
