# The plain-Python lane (label `plain`): the add-on's bpy-free subpackage
# (addon/dance_evolution/pure/), the compiled core `_core` with its stub, and
# the files the documents name, under this build's Python (/usr/bin/python3
# with tools/build.sh), without Blender. One test per file.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB plain_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${plain_tests})
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME plain_${stem}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v ${stem}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(plain_${stem} PROPERTIES
    ENVIRONMENT "DANCEVO_ADDON_SOURCE=${PROJECT_SOURCE_DIR}/addon/dance_evolution;DANCEVO_CORE=$<TARGET_FILE:_core>;PYTHONDONTWRITEBYTECODE=1"
    LABELS plain
    TIMEOUT 300
    # After the add-on's package step, which may relink _core: never read it half-written.
    FIXTURES_REQUIRED dancevo_addon_package)
endforeach()
