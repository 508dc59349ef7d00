# Sources of the midi concern (see cpp/CMakeLists.txt for dancevo_library).
# A Standard MIDI File reader of our own and the four MIDI network inputs.
dancevo_library(midi
  tempo_map.cpp
  track_reader.cpp
  smf_reader.cpp
  metre_grid.cpp
  drum_hits.cpp
  midi_features.cpp
  midi_rhythm.cpp)
target_link_libraries(dancevo_midi PUBLIC dancevo_common)
