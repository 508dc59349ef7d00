# cmake -DSOURCE=addon/dance_evolution -DDESTINATION=build/addon/dance_evolution -DCORE=<_core .so>
#       -P addon/package.cmake
# A fresh copy each time, so a module deleted from the sources does not linger in the package.
foreach(variable SOURCE DESTINATION CORE)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "package.cmake needs -D${variable}=...")
  endif()
endforeach()
if(NOT EXISTS ${CORE})
  message(FATAL_ERROR "${CORE}: the compiled core is not built")
endif()
file(REMOVE_RECURSE ${DESTINATION})
file(COPY ${SOURCE}/ DESTINATION ${DESTINATION}
  FILES_MATCHING PATTERN "*.py"
  PATTERN "__pycache__" EXCLUDE)
file(COPY ${CORE} DESTINATION ${DESTINATION})
