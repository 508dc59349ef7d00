# The figures that judge a dance against its song (dancevo eval-dance).
dancevo_library(measure dance_figures.cpp)
target_link_libraries(dancevo_measure PUBLIC dancevo_motion)
