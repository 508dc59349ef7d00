# Tests of cpp/breeding/: the facade the command line and the Python module share.
dancevo_test(breeding_tests LIBRARIES dancevo_breeding SOURCES
  fits_test.cpp
  new_population_test.cpp
  dancers_test.cpp
  generations_test.cpp
  summary_test.cpp
  variants_test.cpp
  graft_test.cpp
)
