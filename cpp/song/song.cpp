#include "song/song.hpp"

#include <array>
#include <cstdio>
#include <fstream>

#include "midi/smf_reader.hpp"

namespace dancevo::song {

bool is_midi_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 4> magic{};
  return in.read(magic.data(), magic.size()) && std::string(magic.data(), 4) == "MThd";
}

Heard listen(const std::filesystem::path& path, const ListenOptions& options) {
  Heard heard;
  char text[160];
  if (is_midi_file(path)) {
    const midi::MidiFile song = midi::read_smf(path);
    heard.inputs = midi::midi_features(song, options.midi);
    std::snprintf(text, sizeof(text), "MIDI type %d, %zu tracks, %.1f s", song.format,
                  song.track_count, heard.inputs.seconds());
  } else {
    auto analysis =
        audio::analyze_audio_file(path, options.hearing, options.progress, options.keep_traces);
    heard.inputs = std::move(analysis.pulses);
    heard.traces = std::move(analysis.traces);
    std::snprintf(text, sizeof(text), "%s, %.0f Hz, %d channel(s), %.1f s",
                  analysis.source_format.c_str(), analysis.source_sample_rate,
                  analysis.source_channels, heard.inputs.seconds());
  }
  heard.description = text;
  return heard;
}

}  // namespace dancevo::song
