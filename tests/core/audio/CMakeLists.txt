# Tests of cpp/audio/.
dancevo_test(audio_tests LIBRARIES dancevo_audio
  SOURCES band_layout_test.cpp pulse_analyzer_test.cpp audio_file_test.cpp onsets_test.cpp
  bad_audio_test.cpp beat_tracker_test.cpp song_analysis_test.cpp)
# Scored against aubioonset, which it runs through the command line's helper.
dancevo_test(audio_musical_tests LIBRARIES dancevo_audio dancevo_cli_commands
  SOURCES musical_preset_test.cpp)
