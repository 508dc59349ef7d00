#pragma once
// A dancer's performance: its network's outputs over a song turned into joint
// angles at any frame rate (the motor model is in motion/motor.hpp).
//
// Timing. Network step k covers song time [k dt, (k+1) dt), dt = step_seconds,
// and its outputs set the phase rate for that interval. The phase is integrated
// on this step grid and, within a step, grows linearly, so the phase at any time
// t is exact and does not depend on the frame rate:
//
//   phase(t) = phase(k dt) + (t / dt - k) * increment_k,   k = floor(t / dt).
//
// Frame f is at time f / fps. A song of `steps` steps lasts D = steps * dt and has
//
//   frame_count = floor(D * fps + 1e-9) + 1
//
// frames: one at t = 0 and one at every 1/fps up to and including D (the 1e-9
// keeps a last frame that falls on D itself from being lost to rounding in
// D * fps). A frame at or beyond D holds the final phase. A song with no steps
// has one frame, the rest pose. Frames that different rates share (every 1/6 s
// for 24, 30 and 60 fps) get bit-identical angles, because their times are the
// same doubles and the phase is a function of time alone.
#include <cstddef>
#include <span>
#include <vector>

#include "common/rhythm.hpp"
#include "motion/channel_map.hpp"
#include "motion/motion_model.hpp"

namespace dancevo::motion {

// frames x channels joint angles in degrees, row-major (row f is time f / fps).
struct Performance {
  std::size_t frames = 0;
  std::size_t channels = 0;
  double fps = 0.0;
  std::vector<double> degrees;

  double time(std::size_t frame) const noexcept { return static_cast<double>(frame) / fps; }
  std::span<const double> frame(std::size_t f) const noexcept {
    return {degrees.data() + f * channels, channels};
  }
};

// The number of frames of a song of `steps` network steps (see above). Throws
// InputError("<memory>", ...) when step_seconds or fps is not a positive finite
// number, or when the song would have more than a billion frames.
std::size_t frame_count(std::size_t steps, double step_seconds, double fps);

// Turns one dancer's network outputs (steps x map.channels.size(), row-major,
// every value in [0, 1]) into angles. Throws InputError("<memory>", ...) when the
// size does not match steps x channels, an output is outside [0, 1] or not a
// number, or frame_count rejects the timing.
Performance perform(std::span<const float> outputs, std::size_t steps, double step_seconds,
                    double fps, const ChannelMap& map);

// The same, written into caller-owned memory (e.g. a numpy array) that holds
// exactly frame_count(steps, step_seconds, fps) x map.channels.size() values.
void perform_into(std::span<const float> outputs, std::size_t steps, double step_seconds,
                  double fps, const ChannelMap& map, std::span<double> degrees);

// Several dancers on the same song: one Performance per element of `outputs`,
// each exactly as perform() would give it. The dancers are spread over up to one
// thread per core; all input is checked before any work starts, and a bad
// dancer is rejected as perform() would, its problem prefixed "dancer <index>: ".
std::vector<Performance> perform_all(std::span<const std::span<const float>> outputs,
                                     std::size_t steps, double step_seconds, double fps,
                                     const ChannelMap& map);

// The same, into one caller-owned block of dancers x frames x channels values
// (e.g. a 3-D numpy array), dancer after dancer.
void perform_all_into(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map,
                      std::span<double> degrees);

// The same with a motion model: `paper` gives exactly the functions above (and
// ignores the rhythm); `musical` (motion/musical_drive.hpp) needs the rhythm of
// the song the outputs come from (as many steps, the same step length), else
// InputError("<memory>", ...), as for unusable musical parameters.
std::vector<Performance> perform_all(std::span<const std::span<const float>> outputs,
                                     std::size_t steps, double step_seconds, double fps,
                                     const ChannelMap& map, const Motion& motion,
                                     const Rhythm& rhythm);
void perform_all_into(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map, const Motion& motion,
                      const Rhythm& rhythm, std::span<double> degrees);

}  // namespace dancevo::motion
