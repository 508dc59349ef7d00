# Tests of cpp/audio/.
dancevo_test(audio_tests LIBRARIES dancevo_audio
  SOURCES band_layout_test.cpp pulse_analyzer_test.cpp audio_file_test.cpp onsets_test.cpp)
