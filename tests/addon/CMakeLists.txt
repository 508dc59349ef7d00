# The add-on's tests in a real Blender (no mocked bpy), run headless through
# blender_test_runner.py, one Blender process per file (each file imports the
# add-on from its own place: the rigs tests from addon/, the operator tests
# from the packaged build/addon/). Skipped (return code 77) without blender.
find_program(BLENDER_EXECUTABLE NAMES blender DOC "Blender, for the add-on's tests")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(DANCEVO_BLENDER_SKIP 77)

# The packaged add-on is a build product; this fixture makes sure it is fresh.
add_test(NAME addon_package_build
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target addon_package)
set_tests_properties(addon_package_build PROPERTIES FIXTURES_SETUP dancevo_addon_package)

function(dancevo_blender_test name)
  set(files)
  foreach(file ${ARGN})
    list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  if(BLENDER_EXECUTABLE)
    add_test(NAME ${name}
      COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
              --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_test_runner.py -- ${files})
  else()
    add_test(NAME ${name}
      COMMAND ${Python3_EXECUTABLE} -c
              "print('blender is not installed: skipping ${name}'); raise SystemExit(${DANCEVO_BLENDER_SKIP})")
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "DANCEVO_ADDON_DIR=${DANCEVO_ADDON_DIR};DANCEVO_BLENDER=${BLENDER_EXECUTABLE}"
    SKIP_RETURN_CODE ${DANCEVO_BLENDER_SKIP}
    LABELS blender
    TIMEOUT 900)
  if(BLENDER_EXECUTABLE)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED dancevo_addon_package)
  endif()
endfunction()

dancevo_blender_test(blender_rigs_scene_keys test_rigs_scene_keys.py)
dancevo_blender_test(blender_operators test_operators.py)
dancevo_blender_test(blender_operators_files test_operators_files.py)
dancevo_blender_test(blender_operators_parts test_operators_parts.py)
dancevo_blender_test(blender_compat test_compat.py)
dancevo_blender_test(blender_baking test_baking.py)
dancevo_blender_test(blender_export test_export.py)
dancevo_blender_test(blender_farm test_farm.py)
dancevo_blender_test(blender_pictures test_pictures.py)
dancevo_blender_test(blender_bad_inputs test_bad_inputs.py)
dancevo_blender_test(blender_grounding test_grounding.py)

# Tests that need a window (the panels, the modal breeding tool): Blender under
# a virtual X server. Every tests/addon/test_window*.py is one such test.
find_program(XVFB_RUN_EXECUTABLE NAMES xvfb-run DOC "xvfb-run, for the add-on's window tests")
function(dancevo_blender_window_test name)
  set(files)
  foreach(file ${ARGN})
    list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  if(BLENDER_EXECUTABLE AND XVFB_RUN_EXECUTABLE)
    add_test(NAME ${name}
      COMMAND ${XVFB_RUN_EXECUTABLE} -a -s "-screen 0 1600x900x24"
              ${BLENDER_EXECUTABLE} --factory-startup --python-exit-code 1
              --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_test_runner.py -- ${files})
  else()
    add_test(NAME ${name}
      COMMAND ${Python3_EXECUTABLE} -c
              "print('blender or xvfb-run is not installed: skipping ${name}'); raise SystemExit(${DANCEVO_BLENDER_SKIP})")
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "DANCEVO_ADDON_DIR=${DANCEVO_ADDON_DIR};DANCEVO_BLENDER=${BLENDER_EXECUTABLE}"
    SKIP_RETURN_CODE ${DANCEVO_BLENDER_SKIP}
    LABELS "blender;window"
    TIMEOUT 900)
  if(BLENDER_EXECUTABLE AND XVFB_RUN_EXECUTABLE)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED dancevo_addon_package)
  endif()
endfunction()

file(GLOB window_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/test_window*.py)
foreach(file ${window_tests})
  get_filename_component(stem ${file} NAME_WE)
  dancevo_blender_window_test(blender_${stem} ${file})
endforeach()
