# Tests of cpp/measure/.
dancevo_test(measure_tests LIBRARIES dancevo_measure SOURCES dance_figures_test.cpp)
