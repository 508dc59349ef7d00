#pragma once
// The four network inputs a MIDI song gives (the paper: "periodic functions of
// the beat, the measure and the song's length, and the volume of the low drum
// track"), sampled on the audio's step grid. MIDI_INPUTS.md has the formulas.
#include <cstdint>
#include <vector>

#include "common/input_matrix.hpp"
#include "midi/drum_hits.hpp"
#include "midi/midi_file.hpp"

namespace dancevo::midi {

struct MidiFeatureParams {
  // g in I_t = max(x_t, g * I_(t-1)): how much of the drum level survives one
  // step (about 23 ms); 0.8 halves it in about 3 steps (70 ms), like a drum's decay.
  double drum_decay = 0.8;
  // The channel and keys that make the "drums" input: General MIDI kicks and low toms.
  std::uint8_t drum_channel = kDrumChannel;
  std::vector<std::uint8_t> drum_keys{kLowDrumKeys.begin(), kLowDrumKeys.end()};
};

// Columns "beat", "measure", "song", "drums", kind midi, step_seconds =
// kStepSeconds, ceil(end_seconds / kStepSeconds) rows, every value in [0, 1].
// Raises InputError for a song of no length (nothing to dance to) and
// std::invalid_argument for parameters out of range (drum_decay not in [0, 1),
// a channel above 15 or a key above 127).
InputMatrix midi_features(const MidiFile& song, const MidiFeatureParams& params = {});

// The three periodic inputs for a phase in [0, 1): a raised cosine that is 1 at
// phase 0 (on the beat, on the bar line, at the song's start) and 0 half way.
double raised_cosine(double phase);

}  // namespace dancevo::midi
