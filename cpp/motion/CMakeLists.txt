# Sources of the motion concern, added to the core library.
target_sources(dancevo_core PRIVATE)
