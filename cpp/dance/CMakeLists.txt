# Dancers and a song to joint angles: the one place neat and motion meet.
dancevo_library(dance choreographer.cpp)
target_link_libraries(dancevo_dance PUBLIC dancevo_neat dancevo_motion)
