#pragma once
// The rhythm of an audio song as a streaming object, beside the pulses: feed
// the same mono 44.1 kHz samples in blocks of any size. It keeps
//   - the level of every network step's window (kWindowSize samples, no
//     overlap, exactly the windows the pulses hear), for the motion's loudness;
//   - an onset strength every half step (a Hann-windowed FFT of kWindowSize
//     samples every kWindowSize / 2), for the beat tracker: the mean rise in dB
//     of 24 log-spaced bands from 40 Hz to 16 kHz, the bands below 250 Hz
//     counted twice (the kick and the bass carry the beat).
// finish() tracks the beats (audio/beat_tracker.hpp) and returns the Rhythm.
#include <memory>
#include <span>
#include <vector>

#include "audio/beat_tracker.hpp"
#include "common/rhythm.hpp"

namespace dancevo::audio {

// Seconds between onset-strength frames: half a network step.
inline constexpr double kOnsetFrameSeconds = kStepSeconds / 2.0;

class RhythmAnalyzer {
 public:
  RhythmAnalyzer();
  ~RhythmAnalyzer();
  RhythmAnalyzer(RhythmAnalyzer&&) noexcept;
  RhythmAnalyzer& operator=(RhythmAnalyzer&&) noexcept;

  void push(std::span<const float> samples);

  // The onset strength so far, one value per kOnsetFrameSeconds.
  std::span<const float> onset_strength() const noexcept;
  // Levels of the steps so far (see Rhythm::level_db).
  std::span<const float> levels() const noexcept;

  // Levels and tracked beats of everything pushed.
  Rhythm finish(const BeatTrackerParams& params = {}) const;

 private:
  struct Engine;
  std::unique_ptr<Engine> engine_;
};

}  // namespace dancevo::audio
