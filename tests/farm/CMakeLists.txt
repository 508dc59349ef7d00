# The farm (farm/, tools/farm.sh), label "farm": its manifest reader, tasks and records in plain Python;
# the local engine end to end with real Blenders; and real Slurm, a single-node cluster the test starts
# and stops itself (root only: skipped, saying so, otherwise). `ctest -L farm` runs them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(BLENDER_EXECUTABLE NAMES blender DOC "Blender, for the add-on's tests")
set(DANCEVO_FARM_SKIP 77)

add_test(NAME farm_manifest
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_manifest
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(farm_manifest PROPERTIES LABELS farm TIMEOUT 120)

# Blender, the packaged add-on, ffmpeg and the glTF-Validator; test_slurm.py also needs root.
foreach(name local slurm)
  add_test(NAME farm_${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(farm_${name} PROPERTIES
    ENVIRONMENT "DANCEVO_ADDON_DIR=${DANCEVO_ADDON_DIR};DANCEVO_BLENDER=${BLENDER_EXECUTABLE}"
    SKIP_RETURN_CODE ${DANCEVO_FARM_SKIP}
    LABELS "farm;blender"
    TIMEOUT 900
    FIXTURES_REQUIRED dancevo_addon_package)
endforeach()
set_tests_properties(farm_slurm PROPERTIES LABELS "farm;blender;slurm")
