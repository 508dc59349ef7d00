# Pictures the core draws with cairo: the paper's Figure 2, how dancers move
# with their song, and text labels, as RGBA pixels (for Blender) or PNG (for
# files). Linked by the CLI and the bindings.
dancevo_library(figures picture.cpp plot_parts.cpp figure2.cpp dance_figure.cpp stretch.cpp
  label.cpp)
target_link_libraries(dancevo_figures PUBLIC dancevo_common dancevo_audio dancevo_measure
  PRIVATE PkgConfig::CAIRO)
