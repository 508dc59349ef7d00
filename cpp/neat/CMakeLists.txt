# Sources of the neat concern, added to the core library.
target_sources(dancevo_core PRIVATE)
