#pragma once
// A beat tracker for audio songs, so that the `musical` motion model can time
// its moves to the beat as MIDI songs time theirs to the quarter-note grid.
// The method (BEATS.md has the formulas and the measurements):
//   1. onset strength: the rise of log band energies, half a network step apart
//      (audio/rhythm_analyzer.hpp), with its 1-second running mean removed;
//   2. local tempo: the autocorrelation of 8-second stretches every second
//      (smoothed over a few frames), helped by the autocorrelation at 2 and 4
//      beats (bars repeat: a period 3/4 or 4/3 of the beat's does not),
//      weighted by a log-normal prior around 120 bpm (which keeps that help
//      from halving the tempo), and smoothed over the song by a Viterbi path
//      that penalises tempo jumps;
//   3. beats: dynamic programming (Ellis 2007) that rewards strong onsets and
//      penalises intervals away from the local beat period.
// Deterministic: the same envelope always gives the same beats.
#include <cstddef>
#include <span>
#include <vector>

namespace dancevo::audio {

struct BeatTrackerParams {
  double min_bpm = 60.0;  // the slowest and fastest beats considered
  double max_bpm = 200.0;
  double prior_bpm = 120.0;      // where the tempo prior peaks
  double prior_octaves = 0.7;    // its standard deviation, in octaves
  double bar_support = 0.5;      // weight of the autocorrelation at 2 beats
  double phrase_support = 0.25;  // ... and at 4 beats
  double window_seconds = 8.0;   // stretch of one local tempo estimate
  double hop_seconds = 1.0;      // between local estimates
  double tempo_change = 0.05;    // std. dev. of log(period) change per hop
  double tightness = 100.0;      // how strongly beats keep the local period
};

// Throws std::invalid_argument naming the field when a parameter is out of range.
void validate(const BeatTrackerParams& params);

// The envelope the tracker works on: `onset` minus its running mean over about
// one second, rectified and divided by its standard deviation (all zero when
// flat).
std::vector<double> normalised_onsets(std::span<const float> onset, double frame_seconds);

// The local beat period, in frames, at every frame of `onsets` (as returned by
// normalised_onsets).
std::vector<double> local_beat_periods(std::span<const double> onsets, double frame_seconds,
                                       const BeatTrackerParams& params);

// Beat times in seconds (strictly increasing) for an onset-strength envelope
// sampled every `frame_seconds`, frame j describing the moment
// (j + 1) * frame_seconds. Fewer than two frames' worth of envelope gives no beats.
std::vector<double> track_beats(std::span<const float> onset, double frame_seconds,
                                const BeatTrackerParams& params = {});

}  // namespace dancevo::audio
