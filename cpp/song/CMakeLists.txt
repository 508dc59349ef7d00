# Any song in, the network's inputs out: dispatches to audio or midi.
dancevo_library(song song.cpp)
target_link_libraries(dancevo_song PUBLIC dancevo_audio dancevo_midi)
