#include "cli/song_for_file.hpp"

#include <string>

#include "common/errors.hpp"
#include "song/hearing_json.hpp"

namespace dancevo::cli {

song::Heard hear_for_file(const std::filesystem::path& file, InputKind kind,
                          const nlohmann::json& hearing, const std::filesystem::path& song,
                          song::ListenOptions listen) {
  if (kind == InputKind::audio) listen.hearing = song::hearing_from_json(hearing, file);
  song::Heard heard = song::listen(song, listen);
  if (heard.inputs.kind != kind)
    throw InputError(file, std::string("these dancers hear ") +
                               (kind == InputKind::audio ? "audio" : "MIDI") + " songs, but " +
                               song.string() + " is not one");
  return heard;
}

}  // namespace dancevo::cli
