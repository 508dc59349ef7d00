#pragma once
// The rhythm of a MIDI song (common/rhythm.hpp): its beats are the quarter
// notes of its own grid, exact (no tracking needed); its level per step is an
// estimate of loudness from the notes sounding, since there is no audio:
//
//   level_k = 10 log10( sum over notes sounding in step k of (velocity / 127)^2 ) - 12
//
// where a note sounds in the steps from the one it starts in to the one it
// ends in, and at least 0.1 s (a drum hit's note-off often comes after a few
// milliseconds, its sound does not)
// (the power of unit sines at each note's velocity, less 12 dB so that a
// four-note chord at full velocity sits near a loud audio mix). A step with no
// note sounding is silent (kSilentLevelDb).
#include <cstddef>

#include "common/rhythm.hpp"
#include "midi/midi_file.hpp"

namespace dancevo::midi {

// `steps` steps of kStepSeconds: the same count as midi_features' rows.
Rhythm midi_rhythm(const MidiFile& song, std::size_t steps);

}  // namespace dancevo::midi
