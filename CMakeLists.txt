cmake_minimum_required(VERSION 3.25)
project(dance_evolution VERSION 0.1.0 LANGUAGES C CXX)

# Every dependency comes from Debian 12 packages, found through their own
# CMake or pkg-config files: no paths are written here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static core links into the Python module
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DANCEVO_WERROR "Treat compiler warnings as errors" ON)
option(DANCEVO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DANCEVO_PYTHON "Build the pybind11 module for the Blender add-on" ON)
option(DANCEVO_TESTS "Build the GoogleTest tests" ON)
option(DANCEVO_BENCHMARKS "Build the Google Benchmark benchmarks" ON)

include(cpp/warnings.cmake)
include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile>=1.1)  # MP3 support came in 1.1
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(kissfft REQUIRED COMPONENTS SHARED float)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(cpp)
add_subdirectory(tests/fuzz)  # libFuzzer targets, only with -DDANCEVO_FUZZ=ON and clang (tools/fuzz.sh)
if(DANCEVO_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/addon/CMakeLists.txt)
  add_subdirectory(addon)  # the Blender add-on, packaged with the compiled module
endif()

if(DANCEVO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
