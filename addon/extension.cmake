# cmake -DPACKAGE=build/addon/dance_evolution -DMANIFEST=addon/blender_manifest.toml
#       -DPYTHON_VERSION=3.11 -DSTAGE=build/extension -DZIP=build/dance_evolution-...-extension.zip
#       -P addon/extension.cmake
#
# The Blender 4.2+ extension: the packaged add-on (Python files + the compiled core) with the
# manifest at the zip's root, which is what `blender --command extension build` makes too (this
# builds it without a Blender 4.2 on the machine; tools/blender-chroot.sh extension validates and
# installs the result in the chroots' Blenders).
#
# The compiled core serves one Python. Official downloads run 3.11 up to 5.0 and 3.13 from 5.1 on,
# so a 3.11 build gets blender_version_max = 5.1.0 and Blender 5.1+ refuse it with a clear message.
# Other Pythons get no bound: 3.13 serves both the official 5.1+ and Debian trixie's 4.3, 3.14
# Debian sid's 5.2; the add-on's own check (core.py) tells a user whose Blender runs yet another
# Python what to install instead.
foreach(variable PACKAGE MANIFEST PYTHON_VERSION STAGE ZIP)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "extension.cmake needs -D${variable}=...")
  endif()
endforeach()

file(READ ${MANIFEST} manifest)
set(minimum_line "blender_version_min = \"4.2.0\"")
string(FIND "${manifest}" "${minimum_line}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "${MANIFEST}: no line '${minimum_line}' to put the version bounds after")
endif()
if(PYTHON_VERSION STREQUAL "3.11")
  set(bounds "${minimum_line}\nblender_version_max = \"5.1.0\"  # 5.1 and later run Python 3.13")
else()
  set(bounds "${minimum_line}  # core built for Python ${PYTHON_VERSION}: for Blenders that run it")
endif()
string(REPLACE "${minimum_line}" "${bounds}" manifest "${manifest}")

file(REMOVE_RECURSE ${STAGE})
file(COPY ${PACKAGE}/ DESTINATION ${STAGE} PATTERN "__pycache__" EXCLUDE)
file(WRITE ${STAGE}/blender_manifest.toml "${manifest}")
# Written beside, then renamed: an interrupted build never leaves a half zip under the real name.
file(GLOB entries RELATIVE ${STAGE} ${STAGE}/*)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${ZIP}.partial --format=zip ${entries}
  WORKING_DIRECTORY ${STAGE} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(REMOVE ${ZIP}.partial)
  message(FATAL_ERROR "could not write ${ZIP}")
endif()
file(RENAME ${ZIP}.partial ${ZIP})
