#pragma once
// Which motor model turns a dancer's network outputs into joint angles, with its
// parameters. Dancer and population files record it, so that a dancer dances
// the same way on every song and in every tool.
//
// - `paper`: Dubbin & Stanley's motor model exactly (motion/motor.hpp): an
//   output sets the speed of a joint's phase along a sine between its limits.
// - `musical`: the same body and the same reading of the outputs (speed along
//   the sine, a sign change reverses it), timed by the song: the speed is
//   scaled by the song's loudness and accented on its beats, and the sine's
//   reach grows with loudness (motion/musical_drive.hpp; MUSICAL_MOTION.md has
//   the formulas, each choice and the measurements).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace dancevo::motion {

enum class MotionModel { paper, musical };

std::string_view motion_model_name(MotionModel model) noexcept;  // "paper", "musical"
std::optional<MotionModel> motion_model_from_name(std::string_view name) noexcept;

// The `musical` model's constants. Every one is stored in the files that use
// the model, so a later change of a default never changes a saved dance.
struct MusicalParameters {
  // Phase, in radians, that a full output (|2o - 1| = 1) moves a joint per beat
  // at full loudness: pi is half a sine, one side of the joint's range to the
  // other on every beat.
  double phase_per_beat = 3.14159265358979323846;
  // Beat periods outside this range (seconds) count as its ends for the speed,
  // so that a half- or double-time tracking error stays within reason.
  double shortest_beat = 0.3;
  double longest_beat = 1.0;
  // The accent: within each accent period the speed follows
  //   floor + (1 - floor) * a(x) / mean(a),  a(x) = (x / peak) e^(1 - x / peak),
  // x the phase in [0, 1) since the beat: it peaks `accent_peak` of the way in
  // (a move that hits the beat, then settles). Beats longer than
  // `accent_longest` seconds are accented on their halves (or quarters).
  double accent_floor = 0.5;
  double accent_peak = 0.08;
  double accent_longest = 0.55;
  // Loudness: the mean power over a centred window of `loudness_window`
  // seconds, in dB. Below `silence_below_db` the dancer stands still. Between
  // the song's `quiet_percentile` and `loud_percentile` levels (of its
  // non-silent steps; at least `min_dynamic_range_db` apart) the drive rises
  // linearly in dB from `quiet_drive` to 1, clamped to [0, `loudest_drive`].
  double loudness_window = 0.5;
  double silence_below_db = -60.0;
  double quiet_percentile = 2.0;
  double loud_percentile = 98.0;
  double min_dynamic_range_db = 6.0;
  double quiet_drive = 0.1;
  double loudest_drive = 1.15;
  // Outputs are smoothed by a one-pole low-pass of this time constant
  // (seconds) before they set the speed: the network's outputs can flip
  // several times a second, which would make the joints tremble.
  double output_smoothing = 0.06;
  // The reach: a joint moves within `reach` of its range around the rest pose,
  // reach = quiet_reach + (loud_reach - quiet_reach) * (the drive, clamped to
  // [0, 1], averaged over a centred window of `reach_window` seconds).
  double quiet_reach = 0.5;
  double loud_reach = 1.0;
  double reach_window = 2.0;

  friend bool operator==(const MusicalParameters&, const MusicalParameters&) = default;
};

// One parameter as files name it, with the range it must lie in. Validation,
// reading and writing all walk this one list (musical_parameter_fields).
struct MusicalField {
  const char* name;
  double MusicalParameters::*member;
  double low, high;
};
std::span<const MusicalField> musical_parameter_fields() noexcept;

// Why the parameters are unusable ("accent_floor must be a number in [0, 1]"), or nullopt.
std::optional<std::string> find_musical_problem(const MusicalParameters& parameters);

// How a dancer moves: its model, the musical model's parameters (unused by
// `paper`), and whether its feet are put on the floor (a root translation per
// frame that plants the supporting foot; off reproduces the dances of files
// made before grounding existed).
struct Motion {
  MotionModel model = MotionModel::paper;
  MusicalParameters musical;
  bool grounded = false;
  friend bool operator==(const Motion&, const Motion&) = default;
};

// A model with its default parameters, grounded when it is `musical` (the
// paper's dancers never had feet on the floor).
inline Motion motion_with_defaults(MotionModel model) {
  return Motion{model, {}, model == MotionModel::musical};
}

// What new populations dance with: `musical` with its default parameters, grounded.
inline Motion default_motion() { return motion_with_defaults(MotionModel::musical); }

}  // namespace dancevo::motion
