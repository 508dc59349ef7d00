# Sources of the grounding concern (see cpp/CMakeLists.txt for dancevo_library):
# root motion that puts a dancing body on the floor, for the dancers and for any
# rig a dance is baked onto. It stands on motion's retargeting (the same world
# turns a bake keys) and nothing else. The method: GROUNDING.md.
dancevo_library(grounding
  parameters.cpp
  rest_skeleton.cpp
  body.cpp
  contacts.cpp
  support.cpp
  envelope.cpp
  leg_solve.cpp
  planted_legs.cpp
  grounder.cpp
  ground_figures.cpp)
find_package(Threads REQUIRED)  # ground_all_into spreads dances over the cores
target_link_libraries(dancevo_grounding
  PUBLIC dancevo_motion dancevo_common
  PRIVATE Threads::Threads)
