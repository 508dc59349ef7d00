# What every concern shares: the error type for bad input and atomic file writes.
dancevo_library(common atomic_file.cpp)
# Reading JSON with errors that name the file and the place (json_reader.hpp),
# for the data files (formats) and the hand-edited maps (motion).
target_sources(dancevo_common PRIVATE json_reader.cpp)
target_link_libraries(dancevo_common PUBLIC nlohmann_json::nlohmann_json)
