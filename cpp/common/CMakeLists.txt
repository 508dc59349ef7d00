# What every concern shares: the error type for bad input and atomic file writes.
dancevo_library(common atomic_file.cpp)
