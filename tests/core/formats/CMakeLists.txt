# Tests of cpp/formats/: dancer and population files.
dancevo_test(formats_tests LIBRARIES dancevo_formats SOURCES
  dancer_file_test.cpp
  population_file_test.cpp
  fuzz_regressions_test.cpp
)
