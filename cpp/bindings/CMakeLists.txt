# The pybind11 module `_core`, private to the add-on's package. It lands in
# build/python/ (and the add-on's packaging copies it beside its Python code).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_core module.cpp python_errors.cpp hearing_bindings.cpp population_bindings.cpp
  dance_bindings.cpp)
target_link_libraries(_core PRIVATE dancevo_core dancevo_warnings)
target_sources(_core PRIVATE retarget_bindings.cpp)
target_sources(_core PRIVATE figure_bindings.cpp)
target_sources(_core PRIVATE grounding_bindings.cpp)
target_compile_definitions(_core PRIVATE DANCEVO_VERSION="${PROJECT_VERSION}")
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
