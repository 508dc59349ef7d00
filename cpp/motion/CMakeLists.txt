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

# The bone-map presets (BONE_MAPS.md), embedded the same way.
set(bone_map_sources)
foreach(preset dancer rigify-metarig rigify mixamo)
  string(REPLACE "-" "_" symbol ${preset})
  set(preset_json ${CMAKE_CURRENT_SOURCE_DIR}/bone_maps/${preset}.json)
  set(preset_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_bone_map_${symbol}.cpp)
  add_custom_command(
    OUTPUT ${preset_cpp}
    COMMAND ${CMAKE_COMMAND}
      -DINPUT=${preset_json} -DOUTPUT=${preset_cpp}
      -DFUNCTION=bone_map_${symbol}_json -DHEADER=motion/bone_map_presets.hpp
      -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${preset_json} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding bone_maps/${preset}.json"
    VERBATIM)
  list(APPEND bone_map_sources ${preset_cpp})
endforeach()

dancevo_library(motion
  body_parts.cpp
  builtin_channel_maps.cpp
  channel_map.cpp
  motor.cpp
  perform.cpp
  motion_model.cpp
  musical_drive.cpp
  bone_map.cpp
  bone_map_presets.cpp
  retarget.cpp
  retarget_math.cpp
  retarget_simplify.cpp
  bake_keys.cpp
  ${humanoid_34_cpp}
  ${bone_map_sources})
find_package(Threads REQUIRED)  # perform_all spreads dancers over the cores
target_link_libraries(dancevo_motion
  PUBLIC dancevo_common
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
