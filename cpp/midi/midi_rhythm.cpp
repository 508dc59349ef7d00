#include "midi/midi_rhythm.hpp"

#include <algorithm>
#include <cmath>

#include "midi/metre_grid.hpp"

namespace dancevo::midi {

namespace {
constexpr double kMixOffsetDb = -12.0;
constexpr double kShortestNoteSeconds = 0.1;
}  // namespace

Rhythm midi_rhythm(const MidiFile& song, std::size_t steps) {
  Rhythm rhythm;
  rhythm.step_seconds = kStepSeconds;
  for (const auto& beat : beat_times(song)) rhythm.beats.push_back(beat.seconds);
  rhythm.beat_source = rhythm.beats.empty() ? BeatSource::none : BeatSource::midi_grid;

  // Each note adds its power to the steps whose start it covers: a difference
  // array over steps, so that the cost is one pass over notes and one over steps.
  std::vector<double> change(steps + 1, 0.0);
  for (const auto& note : song.notes) {
    const double power = std::pow(note.velocity / 127.0, 2.0);
    // A struck note rings on after a short note-off (drum hits are often a few
    // milliseconds long): it counts for at least kShortestNoteSeconds.
    const double end = std::max(note.end_seconds, note.start_seconds + kShortestNoteSeconds);
    const auto first = static_cast<std::size_t>(note.start_seconds / kStepSeconds);
    const auto last = std::max(first + 1, static_cast<std::size_t>(std::ceil(end / kStepSeconds)));
    if (first >= steps) continue;
    change[first] += power;
    change[std::min(last, steps)] -= power;
  }
  rhythm.level_db.resize(steps);
  double power = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    power += change[k];
    rhythm.level_db[k] = power > 1e-9
                             ? static_cast<float>(std::max<double>(
                                   kSilentLevelDb, 10.0 * std::log10(power) + kMixOffsetDb))
                             : kSilentLevelDb;
  }
  return rhythm;
}

}  // namespace dancevo::midi
