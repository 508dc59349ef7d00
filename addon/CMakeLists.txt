# The Blender add-on, packaged: addon/dance_evolution/**/*.py plus the compiled
# core (_core, cpp/bindings/) copied into build/addon/dance_evolution/, and the
# installable zip build/dance_evolution-<version>.zip (tools/install-addon.sh).
file(GLOB_RECURSE DANCEVO_ADDON_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/dance_evolution/*.py)
list(FILTER DANCEVO_ADDON_SOURCES EXCLUDE REGEX "/__pycache__/")

set(DANCEVO_ADDON_DIR ${PROJECT_BINARY_DIR}/addon CACHE INTERNAL
  "Folder holding the packaged add-on (dance_evolution/)")
set(DANCEVO_ADDON_ZIP ${PROJECT_BINARY_DIR}/dance_evolution-${PROJECT_VERSION}.zip CACHE INTERNAL
  "The installable add-on zip")

# bl_info's version is what Blender shows; it must name the same release as the zip.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/dance_evolution/__init__.py bl_version
  REGEX "\"version\": *\\([0-9]+, *[0-9]+, *[0-9]+\\)")
string(REGEX REPLACE ".*\\(([0-9]+), *([0-9]+), *([0-9]+)\\).*" "\\1.\\2.\\3" bl_version "${bl_version}")
if(NOT bl_version STREQUAL PROJECT_VERSION)
  message(WARNING "addon/dance_evolution/__init__.py: bl_info version ${bl_version} is not the "
                  "project's ${PROJECT_VERSION}")
endif()

add_custom_command(
  OUTPUT ${DANCEVO_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/dance_evolution
          -DDESTINATION=${DANCEVO_ADDON_DIR}/dance_evolution -DCORE=$<TARGET_FILE:_core>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package.cmake
  COMMAND ${CMAKE_COMMAND} -E rm -f ${DANCEVO_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${DANCEVO_ADDON_DIR}
          ${CMAKE_COMMAND} -E tar cf ${DANCEVO_ADDON_ZIP} --format=zip dance_evolution
  DEPENDS ${DANCEVO_ADDON_SOURCES} _core $<TARGET_FILE:_core> ${CMAKE_CURRENT_SOURCE_DIR}/package.cmake
  COMMENT "Packaging the Blender add-on into ${DANCEVO_ADDON_ZIP}"
  VERBATIM)
add_custom_target(addon_package ALL DEPENDS ${DANCEVO_ADDON_ZIP})

# The Blender 4.2+ extension, for this build's Python (extension.cmake says which Blenders that
# serves): build/dance_evolution-<version>-extension-cp3XY-linux_x64.zip. Built with everything.
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the one _core was built for (same cache)
string(REPLACE "." "" DANCEVO_PYTHON_TAG "cp${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
set(DANCEVO_EXTENSION_ZIP
  ${PROJECT_BINARY_DIR}/dance_evolution-${PROJECT_VERSION}-extension-${DANCEVO_PYTHON_TAG}-linux_x64.zip
  CACHE INTERNAL "The installable Blender 4.2+ extension zip")
add_custom_command(
  OUTPUT ${DANCEVO_EXTENSION_ZIP}
  COMMAND ${CMAKE_COMMAND} -DPACKAGE=${DANCEVO_ADDON_DIR}/dance_evolution
          -DMANIFEST=${CMAKE_CURRENT_SOURCE_DIR}/blender_manifest.toml
          -DPYTHON_VERSION=${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}
          -DSTAGE=${PROJECT_BINARY_DIR}/extension -DZIP=${DANCEVO_EXTENSION_ZIP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/extension.cmake
  DEPENDS ${DANCEVO_ADDON_ZIP} ${CMAKE_CURRENT_SOURCE_DIR}/blender_manifest.toml
          ${CMAKE_CURRENT_SOURCE_DIR}/extension.cmake
  COMMENT "Packaging the Blender extension into ${DANCEVO_EXTENSION_ZIP}"
  VERBATIM)
add_custom_target(extension_package ALL DEPENDS ${DANCEVO_EXTENSION_ZIP})
