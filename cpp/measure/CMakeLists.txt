# The figures that judge a dance against its song (dancevo eval-dance), and the
# clip measure of how far a mutation moves a dancer (dancevo eval-mutation).
dancevo_library(measure dance_figures.cpp clips.cpp mutation_distance.cpp)
target_link_libraries(dancevo_measure PUBLIC dancevo_motion dancevo_dance)
