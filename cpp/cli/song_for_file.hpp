#pragma once
// A song as the dancers of a population or dancer file hear it: the commands
// that dance a file's dancers to a song (eval-dance, eval-mutation,
// population mutate) listen the same way and refuse a song of the other kind
// with the same message.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/input_matrix.hpp"
#include "song/song.hpp"

namespace dancevo::cli {

// Listens to `song` with `listen`, the file's `hearing` settings (JSON, for
// audio) put in. Throws InputError naming `file` when its dancers hear the
// other kind of song, or the song's own InputError when it cannot be read.
song::Heard hear_for_file(const std::filesystem::path& file, InputKind kind,
                          const nlohmann::json& hearing, const std::filesystem::path& song,
                          song::ListenOptions listen = {});

}  // namespace dancevo::cli
