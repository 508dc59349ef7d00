# Tests mirror the core: tests/core/<concern>/ tests cpp/<concern>/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Test data made or kept by the project, and the shared media beside the
# project's root (../shared/media), which some tests read when it is there.
set(DANCEVO_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(DANCEVO_SHARED_MEDIA ${PROJECT_SOURCE_DIR}/../shared/media ABSOLUTE)

# dancevo_test(NAME LIBRARIES dancevo_midi ... SOURCES a_test.cpp ...): a test
# links only the concerns it tests, so that each concern builds on its own.
function(dancevo_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES;SOURCES")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} dancevo_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DANCEVO_TEST_DATA="${DANCEVO_TEST_DATA}" DANCEVO_SHARED_MEDIA="${DANCEVO_SHARED_MEDIA}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
if(DANCEVO_PYTHON)
  add_subdirectory(plain)  # plain Python, no Blender: the add-on's pure/, _core and its stub
endif()
if(DANCEVO_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/addon/CMakeLists.txt)
  add_subdirectory(addon)  # in a real Blender
  add_subdirectory(package)  # the installable zips
  add_subdirectory(farm)  # bakes and renders as jobs: the local engine and a real single-node Slurm
endif()
if(DANCEVO_BENCHMARKS)
  add_subdirectory(bench)
endif()
