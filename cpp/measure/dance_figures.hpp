#pragma once
// The figures that say whether a dance follows its song, as an animator would
// judge it: does the dancer stand still in silence, move more when the music is
// louder, hit the beat; how fast does it move; do five dancers dance
// differently. `dancevo eval-dance` prints them; MUSICAL_MOTION.md gives the
// measurements. Definitions:
//
// - joint speed at frame f: the mean over the channels of |a_f - a_(f-1)| * fps,
//   degrees per second (frame 0 takes frame 1's);
// - silent stretches: runs of at least 2 s of steps whose level is below
//   -60 dB (Rhythm::level_db: 10 log10 of the mean square; full scale is 0);
// - silence ratio: the mean joint speed inside silent stretches over the mean
//   outside them (NaN when the song has none);
// - loudness r: Pearson's r, over 0.5 s windows that touch no silent stretch,
//   between the window's mean joint speed and its level in dB (10 log10 of the
//   mean power of the steps whose centre lies in it);
// - beat modulation: the joint speed of the frames between the first and the
//   last beat (outside silent stretches) folded over the beat phase into 8
//   bins: (max - min) / mean of the bins' means; its control folds over a grid
//   13% too slow (every beat time b moved to b_0 + 1.13 (b - b_0));
// - mean speed: the mean joint speed outside silent stretches;
// - variety (of several dancers): the median over pairs of the mean absolute
//   difference of their joint angles over all frames and channels, degrees.
#include <array>
#include <span>
#include <vector>

#include "common/rhythm.hpp"
#include "motion/perform.hpp"

namespace dancevo::measure {

inline constexpr double kSilenceBelowDb = -60.0;
inline constexpr double kShortestSilenceSeconds = 2.0;
inline constexpr double kLoudnessWindowSeconds = 0.5;
inline constexpr std::size_t kBeatBins = 8;
inline constexpr double kControlStretch = 1.13;

struct Stretch {
  double from = 0.0, to = 0.0;  // seconds
};

std::vector<double> joint_speed(const motion::Performance& performance);

std::vector<Stretch> silent_stretches(const Rhythm& rhythm, double below_db = kSilenceBelowDb,
                                      double shortest_seconds = kShortestSilenceSeconds);

struct BeatFold {
  double modulation = 0.0;                  // (max - min) / mean; NaN without two beats
  std::array<double, kBeatBins> profile{};  // each bin's mean speed / the mean of the bins
};

struct DanceFigures {
  double silence_ratio = 0.0;  // NaN when there is no silent stretch
  double loudness_r = 0.0;     // NaN with fewer than 3 windows or no variation
  BeatFold beat;
  double beat_control = 0.0;
  double mean_speed = 0.0;  // degrees per second
};

// `beats` are the beat times to fold over (a truth file's, or rhythm.beats).
DanceFigures dance_figures(const motion::Performance& performance, const Rhythm& rhythm,
                           std::span<const double> beats);

// Speed folded over a beat grid, outside the silent stretches.
BeatFold fold_over_beats(std::span<const double> speed, double fps, std::span<const double> beats,
                         std::span<const Stretch> silent);

// Throws std::invalid_argument when the performances differ in shape.
double variety(std::span<const motion::Performance> performances);

}  // namespace dancevo::measure
