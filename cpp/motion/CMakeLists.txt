# Sources of the motion concern (see cpp/CMakeLists.txt for dancevo_library):
# the channel maps (the body, as data) and the motor model that turns network
# outputs into joint angles. It depends on nothing but common: its input is the
# network's outputs as a plain matrix.

# humanoid-34.json goes into the library as a raw string literal, regenerated
# whenever the JSON changes, so the binary needs no file at run time.
set(humanoid_34_json ${CMAKE_CURRENT_SOURCE_DIR}/channel_maps/humanoid-34.json)
set(humanoid_34_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_humanoid_34.cpp)
add_custom_command(
  OUTPUT ${humanoid_34_cpp}
  COMMAND ${CMAKE_COMMAND}
    -DINPUT=${humanoid_34_json} -DOUTPUT=${humanoid_34_cpp}
    -DFUNCTION=humanoid_34_json -DHEADER=motion/builtin_channel_maps.hpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${humanoid_34_json} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding channel_maps/humanoid-34.json"
  VERBATIM)

dancevo_library(motion
  builtin_channel_maps.cpp
  channel_map.cpp
  motor.cpp
  perform.cpp
  ${humanoid_34_cpp})
find_package(Threads REQUIRED)  # perform_all spreads dancers over the cores
target_link_libraries(dancevo_motion
  PUBLIC dancevo_common
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
