#pragma once
// The `musical` motion model's timing (motion/motion_model.hpp): what the song
// does to every dancer alike, computed once per song from its Rhythm. Per
// network step k:
//
//   L_k      loudness drive: 0 in silence, quiet_drive at the song's quiet
//            level, 1 at its loud level, linear in dB between;
//   T_k, x_k the beat's period (seconds) and the phase since the beat, in
//            [0, 1), at the step's centre; x'_k the accent phase (x_k, or its
//            halves/quarters for beats longer than accent_longest);
//   g(x')    the accent shape, mean 1 over a period;
//   phase_rate_k = phase_per_beat / clamp(T_k, shortest_beat, longest_beat)
//                  * L_k * g(x'_k)                      radians per second
//   reach_k  = quiet_reach + (loud_reach - quiet_reach) * mean of clamp(L, 0, 1)
//              over a centred reach_window.
//
// A dancer's joint c then turns its phase by smooth(2 o_c - 1) * phase_rate_k
// per second and sits at rest + reach_k * (m + h sin(phase) - rest)
// (motion/perform.hpp). MUSICAL_MOTION.md explains every choice.
#include <cstddef>
#include <span>
#include <vector>

#include "common/rhythm.hpp"
#include "motion/motion_model.hpp"

namespace dancevo::motion {

struct MusicalDrive {
  double step_seconds = 0.0;
  std::vector<double> phase_rate;  // radians of phase per second at |2o - 1| = 1
  std::vector<double> reach;       // in [quiet_reach, loud_reach]
  std::size_t steps() const noexcept { return phase_rate.size(); }
};

// Throws std::invalid_argument for unusable parameters (find_musical_problem)
// or a rhythm whose step is not positive.
MusicalDrive musical_drive(const Rhythm& rhythm, const MusicalParameters& parameters);

// The pieces, for tests and pictures.
std::vector<double> loudness_drive(std::span<const float> level_db, double step_seconds,
                                   const MusicalParameters& parameters);

struct BeatClock {
  std::vector<double> period;  // seconds, per step
  std::vector<double> phase;   // in [0, 1), per step
};
// With no beats the clock runs at 120 bpm from time 0; before the first beat
// and after the last it runs on with the first and last interval.
BeatClock beat_clock(std::span<const double> beats, std::size_t steps, double step_seconds);

// g(x) of the accent, mean 1 over x in [0, 1).
double accent(double phase, const MusicalParameters& parameters);

}  // namespace dancevo::motion
