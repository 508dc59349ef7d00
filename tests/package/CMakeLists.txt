# The installable files the build makes, checked without Blender (Blender's own validator runs on
# the extension in the chroots: tools/blender-chroot.sh extension).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME extension_package_build
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target extension_package)
# After the add-on's own packaging step: two builds in one folder at once would trip over each other.
set_tests_properties(extension_package_build PROPERTIES
  FIXTURES_SETUP dancevo_extension_package FIXTURES_REQUIRED dancevo_addon_package)
add_test(NAME extension_zip_layout
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_extension_zip.py
          ${DANCEVO_EXTENSION_ZIP} ${DANCEVO_ADDON_ZIP}
          ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
set_tests_properties(extension_zip_layout PROPERTIES FIXTURES_REQUIRED dancevo_extension_package)
