# Breeding as the command line and the Python module both do it: new populations
# (from a seed or from saved dancers), whether a dancer fits a population or a
# song, loading and saving one dancer, walking the generation tree, and the
# summary of the dancers. The `dancevo` command and the `_core` module are thin
# adapters over it, so each rule lives here once.
dancevo_library(breeding fits.cpp new_population.cpp dancers.cpp generations.cpp summary.cpp
                 variants.cpp mutate.cpp graft.cpp)
target_link_libraries(dancevo_breeding PUBLIC dancevo_formats dancevo_song dancevo_measure)
