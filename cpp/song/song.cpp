#include "song/song.hpp"

#include <array>
#include <cstdio>
#include <fstream>

#include "common/errors.hpp"
#include "midi/midi_rhythm.hpp"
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
    if (options.silence)
      throw InputError(path, "silence can only be spliced into audio songs, not MIDI files");
    const midi::MidiFile song = midi::read_smf(path);
    heard.inputs = midi::midi_features(song, options.midi);
    if (options.rhythm) heard.rhythm = midi::midi_rhythm(song, heard.inputs.steps());
    std::snprintf(text, sizeof(text), "MIDI type %d, %zu tracks, %.1f s", song.format,
                  song.track_count, heard.inputs.seconds());
  } else {
    audio::AudioAnalysisOptions analysis_options;
    analysis_options.keep_traces = options.keep_traces;
    analysis_options.rhythm = options.rhythm;
    analysis_options.beats = options.beats;
    analysis_options.silence = options.silence;
    auto analysis =
        audio::analyze_audio_file(path, options.hearing, options.progress, analysis_options);
    heard.inputs = std::move(analysis.pulses);
    heard.rhythm = std::move(analysis.rhythm);
    heard.traces = std::move(analysis.traces);
    std::snprintf(text, sizeof(text), "%s, %.0f Hz, %d channel(s), %.1f s",
                  analysis.source_format.c_str(), analysis.source_sample_rate,
                  analysis.source_channels, heard.inputs.seconds());
  }
  heard.description = text;
  return heard;
}

}  // namespace dancevo::song
