#pragma once
// Any song in, what a dancer hears out: audio files give the 16 pulses, MIDI
// files the 4 MIDI inputs. The rest of the product (CLI, add-on) calls only this.
#include <filesystem>
#include <optional>
#include <string>

#include "audio/hearing_params.hpp"
#include "audio/pulse_analyzer.hpp"
#include "audio/song_analysis.hpp"
#include "common/input_matrix.hpp"
#include "common/rhythm.hpp"
#include "midi/midi_features.hpp"

namespace dancevo::song {

struct ListenOptions {
  audio::HearingParams hearing = audio::musical_preset();  // for audio files
  midi::MidiFeatureParams midi;                            // for MIDI files
  audio::Progress progress;                                // optional
  bool keep_traces = false;        // keep Figure 2's energies and ratios (audio only)
  bool rhythm = true;              // beats and levels for the motion (common/rhythm.hpp)
  audio::BeatTrackerParams beats;  // for audio files
  std::optional<audio::SilenceSplice> silence;  // audio only: for measuring dances
};

struct Heard {
  InputMatrix inputs;
  Rhythm rhythm;              // empty unless asked for; as many steps as inputs
  audio::PulseTraces traces;  // empty for MIDI, or unless asked for
  std::string description;    // e.g. "FLAC, 44100 Hz, 2 channels, 65.0 s"
};

// Whether the file is a Standard MIDI File, by its first bytes ("MThd"), so a
// misnamed file is still heard for what it is.
bool is_midi_file(const std::filesystem::path& path);

// Throws InputError naming the file and the problem for anything unreadable.
Heard listen(const std::filesystem::path& path, const ListenOptions& options = {});

}  // namespace dancevo::song
