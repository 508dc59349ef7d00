# Tests of cpp/figures/: Figure 2, its stretch, labels and PNG encoding (decoded
# back with cairo). Suites are named Figure* so that `ctest -R Figure` runs them all.
dancevo_test(figures_tests LIBRARIES dancevo_figures dancevo_song PkgConfig::CAIRO
  SOURCES figure2_test.cpp stretch_test.cpp label_png_test.cpp)
