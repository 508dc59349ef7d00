# Sources of the midi concern, added to the core library.
target_sources(dancevo_core PRIVATE)
