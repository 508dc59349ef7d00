# Tests of cpp/grounding/: suites Grounding*, on synthetic poses of the dancer's
# rig and of rigs made from it, and on its body mesh (tests/data/grounding);
# TwistSearch, the leg solve's order of twists on made-up limits; BridgeFlips,
# the solve's flips bridged on a made-up planted dance.
dancevo_test(grounding_tests
  LIBRARIES dancevo_grounding dancevo_motion nlohmann_json::nlohmann_json
  SOURCES envelope_test.cpp grounder_test.cpp grounder_errors_test.cpp figures_test.cpp
          twist_search_test.cpp bridge_flips_test.cpp)
# The figures on real dances of the shared songs (hearing, breeding and the
# musical model make them).
dancevo_test(grounding_song_tests
  LIBRARIES dancevo_core
  SOURCES songs_test.cpp)
