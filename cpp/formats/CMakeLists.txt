# The project's data files: dancer files and population files (see
# FILE_FORMATS.md), versioned JSON that other tools can read, read as data only.
dancevo_library(formats
  input_kinds.cpp
  timestamp.cpp
  json_writer.cpp
  file_header.cpp
  genome_json.cpp
  genome_table_json.cpp
  parameters_json.cpp
  motion_json.cpp
  slot_json.cpp
  dancer_file.cpp
  population_file.cpp
)
# motion: a dancer file names the body its outputs drive, and the humanoid's
# channel count lives there (motion::kChannelCount).
target_link_libraries(dancevo_formats PUBLIC dancevo_neat dancevo_motion dancevo_common)
