# libFuzzer targets for every reader of untrusted input: MIDI files, audio
# files, dancer files and population files. Built only with -DDANCEVO_FUZZ=ON
# and clang (tools/fuzz.sh does both, into build-fuzz/); see tests/BAD_INPUTS.md.
option(DANCEVO_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(NOT DANCEVO_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DANCEVO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The core libraries the targets reach get libFuzzer's coverage instrumentation;
# AddressSanitizer and UBSan come from DANCEVO_SANITIZE (cpp/warnings.cmake).
foreach(concern common audio midi song neat formats)
  target_compile_options(dancevo_${concern} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# dancevo_fuzzer(NAME LIBRARIES ...): tests/fuzz/NAME.cpp becomes the fuzzer NAME.
function(dancevo_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} dancevo_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

dancevo_fuzzer(fuzz_midi dancevo_midi)
dancevo_fuzzer(fuzz_audio dancevo_song)
dancevo_fuzzer(fuzz_dancer dancevo_formats dancevo_song)
dancevo_fuzzer(fuzz_population dancevo_formats)
