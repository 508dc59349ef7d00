# Any song in, the network's inputs out: dispatches to audio or midi; and the
# hearing settings as the JSON that dancer files carry.
dancevo_library(song song.cpp hearing_json.cpp)
target_link_libraries(dancevo_song PUBLIC dancevo_audio dancevo_midi nlohmann_json::nlohmann_json)
