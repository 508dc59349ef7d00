# Google Benchmark: one executable per concern, named <concern>_bench.cpp.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dancevo_core dancevo_cli_commands dancevo_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    DANCEVO_TEST_DATA="${DANCEVO_TEST_DATA}" DANCEVO_SHARED_MEDIA="${DANCEVO_SHARED_MEDIA}")
endforeach()
