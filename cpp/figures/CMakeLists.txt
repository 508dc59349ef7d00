# Pictures the core draws with cairo: the paper's Figure 2 and text labels, as
# RGBA pixels (for Blender) or PNG (for files). Linked by the CLI and the bindings.
dancevo_library(figures picture.cpp figure2.cpp stretch.cpp label.cpp)
target_link_libraries(dancevo_figures PUBLIC dancevo_common dancevo_audio PRIVATE PkgConfig::CAIRO)
