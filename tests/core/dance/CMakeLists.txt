# Tests of cpp/dance/.
dancevo_test(dance_tests LIBRARIES dancevo_dance dancevo_song SOURCES choreographer_test.cpp)
