#pragma once
// What the body hears beside the network's inputs: where the song's beats fall
// and how loud it is, step by step. The `musical` motion model times its moves
// by these (motion/musical_drive.hpp); the `paper` model ignores them. Audio
// songs get their beats from the beat tracker (audio/beat_tracker.hpp), MIDI
// songs from their own quarter-note grid.
#include <cstddef>
#include <vector>

#include "common/input_matrix.hpp"

namespace dancevo {

// A level this low means digital silence (10 log10 of a mean square of 1e-12).
inline constexpr float kSilentLevelDb = -120.0f;

enum class BeatSource { tracked, midi_grid, none };

struct Rhythm {
  double step_seconds = kStepSeconds;
  // Beat times in seconds, strictly increasing; may be empty (a silent or very
  // short song).
  std::vector<double> beats;
  BeatSource beat_source = BeatSource::none;
  // Per network step: the loudness of the step's window, 10 log10(mean square)
  // (a full-scale sine is -3 dB), never below kSilentLevelDb. For MIDI songs an
  // estimate from the notes sounding (midi/midi_rhythm.hpp).
  std::vector<float> level_db;

  std::size_t steps() const noexcept { return level_db.size(); }
};

}  // namespace dancevo
