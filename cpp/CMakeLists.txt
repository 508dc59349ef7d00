# The core, one static library per concern. The arrows point one way:
#   song -> audio, midi     formats -> neat, motion     dance -> neat, motion     measure -> motion, dance
#   figures -> audio, measure     breeding -> formats, song     grounding -> motion
#   (all on common)
#   cli, bindings -> all
# dancevo_core gathers them for the command-line tool and the Python module.
function(dancevo_library name)
  add_library(dancevo_${name} STATIC ${ARGN})
  target_include_directories(dancevo_${name} PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
  target_link_libraries(dancevo_${name} PRIVATE dancevo_warnings)
endfunction()

add_subdirectory(common)
add_subdirectory(audio)
add_subdirectory(midi)
add_subdirectory(song)
add_subdirectory(neat)
add_subdirectory(motion)
add_subdirectory(formats)
add_subdirectory(dance)
add_subdirectory(breeding)
add_subdirectory(figures)
add_subdirectory(measure)
add_subdirectory(grounding)

add_library(dancevo_core INTERFACE)
target_link_libraries(dancevo_core INTERFACE
  dancevo_common dancevo_audio dancevo_midi dancevo_song dancevo_neat dancevo_formats dancevo_motion
  dancevo_dance dancevo_breeding dancevo_measure dancevo_figures dancevo_grounding)

add_subdirectory(cli)
if(DANCEVO_PYTHON)
  add_subdirectory(bindings)
endif()
