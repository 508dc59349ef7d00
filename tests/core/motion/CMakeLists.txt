# Tests of cpp/motion/. Suites are named Motion* so that `ctest -R Motion` runs them all.
dancevo_test(motion_tests
  LIBRARIES dancevo_motion nlohmann_json::nlohmann_json
  SOURCES channel_map_test.cpp motor_test.cpp perform_test.cpp sine_test.cpp
    musical_drive_test.cpp body_parts_test.cpp)
target_compile_definitions(motion_tests PRIVATE
  DANCEVO_MOTION_SOURCE="${PROJECT_SOURCE_DIR}/cpp/motion")

# Bone maps and retargeting onto other rigs: suites BoneMap* and Retarget*.
dancevo_test(bake_tests
  LIBRARIES dancevo_motion dancevo_common nlohmann_json::nlohmann_json
  SOURCES bone_map_test.cpp bone_map_root_test.cpp retarget_rest_test.cpp retarget_map_test.cpp retarget_keys_test.cpp
          bake_keys_test.cpp retarget_turns_from_test.cpp)
target_compile_definitions(bake_tests PRIVATE
  DANCEVO_MOTION_SOURCE="${PROJECT_SOURCE_DIR}/cpp/motion")
