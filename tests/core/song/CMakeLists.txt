# Tests of cpp/song/.
dancevo_test(song_tests LIBRARIES dancevo_song SOURCES song_test.cpp hearing_json_test.cpp
  fuzz_regressions_test.cpp)
