#include "motion/perform.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "common/errors.hpp"
#include "common/input_matrix.hpp"
#include "common/parallel.hpp"
#include "motion/motor.hpp"
#include "motion/musical_drive.hpp"
#include "motion/sine.hpp"

namespace dancevo::motion {

namespace {

const char* const kMemory = "<memory>";

// Past this many frames (over 9 hours at 30 fps) the timing is surely a mistake,
// and the allocation would be one too.
constexpr double kMaxFrames = 1e9;

void check_outputs(std::span<const float> outputs, std::size_t steps, const ChannelMap& map) {
  const std::size_t channels = map.channels.size();
  if (channels == 0) throw InputError(kMemory, "the channel map \"" + map.name + "\" is empty");
  if (outputs.size() / channels != steps || outputs.size() % channels != 0) {
    throw InputError(kMemory, "got " + std::to_string(outputs.size()) +
                                  " network outputs, expected " + std::to_string(steps) +
                                  " steps x " + std::to_string(channels) + " channels");
  }
  // One cheap pass that the compiler vectorises; the slow search for the culprit
  // only runs when there is one. The negated test also catches NaN.
  unsigned invalid = 0;
  for (const float output : outputs) {
    invalid |= static_cast<unsigned>(!(output >= 0.0f)) | static_cast<unsigned>(!(output <= 1.0f));
  }
  if (invalid == 0) return;
  const auto bad = std::find_if(outputs.begin(), outputs.end(),
                                [](float output) { return !(output >= 0.0f && output <= 1.0f); });
  const auto index = static_cast<std::size_t>(bad - outputs.begin());
  std::ostringstream problem;
  problem << "network output at step " << index / channels << ", channel "
          << map.channels[index % channels].name << " is " << *bad << ", outside [0, 1]";
  throw InputError(kMemory, problem.str());
}

// Per-channel constants and the running phase, laid out as plain arrays so that
// the loop over channels vectorises.
struct ChannelState {
  explicit ChannelState(const ChannelMap& map)
      : middle(map.channels.size()),
        half_range(map.channels.size()),
        lowest(map.channels.size()),
        highest(map.channels.size()),
        rest(map.channels.size()),
        phase(map.channels.size()),
        increment(map.channels.size(), 0.0),
        smoothed(map.channels.size(), 0.0) {
    for (std::size_t c = 0; c < map.channels.size(); ++c) {
      const Channel& channel = map.channels[c];
      middle[c] = channel.middle_degrees();
      half_range[c] = channel.half_range_degrees();
      lowest[c] = channel.min_degrees;
      highest[c] = channel.max_degrees;
      rest[c] = std::clamp(0.0, channel.min_degrees, channel.max_degrees);
      phase[c] = initial_phase(channel);
    }
  }

  std::vector<double> middle, half_range, lowest, highest;
  std::vector<double> rest;       // the rest pose's angle (0), within the limits
  std::vector<double> phase;      // at the start of the current step
  std::vector<double> increment;  // phase gained over the whole current step
  std::vector<double> smoothed;   // musical: the low-passed 2o - 1
};

struct Timing {
  std::size_t steps = 0;
  std::size_t frames = 0;
  double step_seconds = 0.0;
  double fps = 0.0;
  double step_scale = 0.0;  // step_seconds / kStepSeconds: rates are per reference step
};

// Nearly all the time goes here, in the sine of every channel at every frame.
// On x86-64 Linux the compiler builds this loop three times (SSE2, AVX2,
// AVX-512) and the loader picks the widest the processor has; elsewhere there is
// one portable build. The builds give the same doubles to the bit: each lane does
// the portable build's operations in its order, and no multiply-add is fused
// (-ffp-contract=off, cpp/warnings.cmake). A
// ThreadSanitizer build has the portable one (the loader would run the clones'
// resolver before the sanitizer is ready).
#if defined(__x86_64__) && defined(__linux__) && defined(__has_attribute) && \
    !defined(__SANITIZE_THREAD__)
#if __has_attribute(target_clones)
#define DANCEVO_MOTION_WIDEST_VECTORS \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#endif
#ifndef DANCEVO_MOTION_WIDEST_VECTORS
#define DANCEVO_MOTION_WIDEST_VECTORS
#endif

// Where frame f falls on the step grid: its step (timing.steps past the end)
// and how far into it. Time and position come from f alone (never
// accumulated), so that equal times at different frame rates give equal doubles.
struct FramePlace {
  std::size_t step;
  double within;
};
inline FramePlace place_of(std::size_t f, const Timing& timing) {
  const double time = static_cast<double>(f) / timing.fps;
  const double position = time / timing.step_seconds;
  if (position < static_cast<double>(timing.steps)) {
    const auto step = static_cast<std::size_t>(position);
    return {step, position - static_cast<double>(step)};
  }
  return {timing.steps, 0.0};
}

// Both models' walk through the song: each frame's place, the phases advanced
// by whole steps up to it (load_increments(k) sets step k's increments), then
// pose(place, row) writes the frame's angles from the phases at the start of
// its step. phase[] always holds the phase at the start of the current step.
// Forced inline, with its lambdas, so that each target clone of the renderers
// (below) gets the pose loop in its own vector width, not the default build's.
template <typename LoadIncrements, typename Pose>
[[gnu::always_inline]] inline void walk_frames(const Timing& timing, ChannelState& state,
                                               const LoadIncrements& load_increments,
                                               const Pose& pose, double* degrees) {
  const std::size_t channels = state.phase.size();
  double* const phase = state.phase.data();
  const double* const increment = state.increment.data();
  std::size_t step = 0;
  load_increments(step);
  for (std::size_t f = 0; f < timing.frames; ++f) {
    const FramePlace place = place_of(f, timing);
    while (step < place.step) {
      for (std::size_t c = 0; c < channels; ++c) phase[c] += increment[c];
      load_increments(++step);
    }
    pose(place, degrees + f * channels);
  }
}

DANCEVO_MOTION_WIDEST_VECTORS
void render(const float* outputs, const Timing& timing, ChannelState& state, double* degrees) {
  const std::size_t channels = state.phase.size();
  double* const phase = state.phase.data();
  double* const increment = state.increment.data();
  const double* const middle = state.middle.data();
  const double* const half_range = state.half_range.data();
  const double* const lowest = state.lowest.data();
  const double* const highest = state.highest.data();

  const auto load_increments = [&](std::size_t step) {
    if (step >= timing.steps) {
      std::fill(increment, increment + channels, 0.0);  // past the end: hold the last pose
      return;
    }
    const float* row = outputs + step * channels;
    for (std::size_t c = 0; c < channels; ++c)
      increment[c] = phase_rate(row[c]) * timing.step_scale;
  };

  walk_frames(
      timing, state, load_increments,
      [&](const FramePlace& place, double* row) __attribute__((always_inline)) {
        const double within = place.within;
        for (std::size_t c = 0; c < channels; ++c) {
          const double angle = middle[c] + half_range[c] * detail::vectorizable_sine(
                                                               phase[c] + within * increment[c]);
          row[c] = std::min(std::max(angle, lowest[c]), highest[c]);
        }
      },
      degrees);
}

// The `musical` model (motion/musical_drive.hpp): the outputs, smoothed, scale
// the song's phase rate; the pose is the sine's angle pulled toward rest by the
// reach. Past the song's end the last pose holds.
DANCEVO_MOTION_WIDEST_VECTORS
void render_musical(const float* outputs, const Timing& timing, const MusicalDrive& drive,
                    double smoothing, ChannelState& state, double* degrees) {
  const std::size_t channels = state.phase.size();
  double* const phase = state.phase.data();
  double* const increment = state.increment.data();
  double* const smoothed = state.smoothed.data();
  const double* const middle = state.middle.data();
  const double* const half_range = state.half_range.data();
  const double* const rest = state.rest.data();
  const double* const lowest = state.lowest.data();
  const double* const highest = state.highest.data();

  const auto load_increments = [&](std::size_t step) {
    if (step >= timing.steps) {
      std::fill(increment, increment + channels, 0.0);
      return;
    }
    const float* row = outputs + step * channels;
    // A one-pole low-pass of 2o - 1, starting from the first step's value.
    const double keep = step == 0 ? 0.0 : smoothing;
    const double scale = drive.phase_rate[step] * timing.step_seconds;
    for (std::size_t c = 0; c < channels; ++c) {
      const double signed_speed = 2.0 * static_cast<double>(row[c]) - 1.0;
      smoothed[c] = keep * smoothed[c] + (1.0 - keep) * signed_speed;
      increment[c] = smoothed[c] * scale;
    }
  };

  walk_frames(
      timing, state, load_increments,
      [&](const FramePlace& place, double* row) __attribute__((always_inline)) {
        const double within = place.within;
        const double reach =
            drive.reach.empty() ? 1.0 : drive.reach[std::min(place.step, drive.reach.size() - 1)];
        for (std::size_t c = 0; c < channels; ++c) {
          const double full = middle[c] + half_range[c] * detail::vectorizable_sine(
                                                              phase[c] + within * increment[c]);
          const double angle = rest[c] + reach * (full - rest[c]);
          row[c] = std::min(std::max(angle, lowest[c]), highest[c]);
        }
      },
      degrees);
}

}  // namespace

std::size_t frame_count(std::size_t steps, double step_seconds, double fps) {
  if (!(std::isfinite(step_seconds) && step_seconds > 0.0)) {
    throw InputError(kMemory, "step_seconds must be a positive number");
  }
  if (!(std::isfinite(fps) && fps > 0.0)) {
    throw InputError(kMemory, "fps must be a positive number");
  }
  const double last_frame = std::floor(static_cast<double>(steps) * step_seconds * fps + 1e-9);
  if (!(last_frame < kMaxFrames)) {
    throw InputError(kMemory, "the song would have more than a billion frames");
  }
  return static_cast<std::size_t>(last_frame) + 1;
}

void perform_into(std::span<const float> outputs, std::size_t steps, double step_seconds,
                  double fps, const ChannelMap& map, std::span<double> degrees) {
  const std::size_t frames = frame_count(steps, step_seconds, fps);
  check_outputs(outputs, steps, map);
  const std::size_t channels = map.channels.size();
  if (degrees.size() != frames * channels) {
    throw InputError(kMemory, "the angle buffer holds " + std::to_string(degrees.size()) +
                                  " values, expected " + std::to_string(frames) + " frames x " +
                                  std::to_string(channels) + " channels");
  }

  ChannelState state(map);
  const Timing timing{steps, frames, step_seconds, fps, step_seconds / kStepSeconds};
  render(outputs.data(), timing, state, degrees.data());
}

Performance perform(std::span<const float> outputs, std::size_t steps, double step_seconds,
                    double fps, const ChannelMap& map) {
  Performance performance;
  performance.frames = frame_count(steps, step_seconds, fps);
  performance.channels = map.channels.size();
  performance.fps = fps;
  performance.degrees.resize(performance.frames * performance.channels);
  perform_into(outputs, steps, step_seconds, fps, map, performance.degrees);
  return performance;
}

namespace {

// What the motion model adds to the outputs: nothing for `paper`; for
// `musical`, the song's drive and the outputs' smoothing (the fraction of the
// smoothed value kept from one step to the next).
struct Style {
  const MusicalDrive* drive = nullptr;
  double keep = 0.0;
};

void render_one(const float* outputs, const Timing& timing, const Style& style, ChannelState& state,
                double* degrees) {
  if (style.drive == nullptr)
    render(outputs, timing, state, degrees);
  else
    render_musical(outputs, timing, *style.drive, style.keep, state, degrees);
}

// Renders several dancers, each into its own destination, on up to one thread
// per core. Everything that can fail (checks, allocation) happens before the
// workers start, so they cannot throw; if no thread can be started, the calling
// thread does all the work.
void render_all(std::span<const std::span<const float>> outputs, const Timing& timing,
                const ChannelMap& map, const Style& style, std::span<double* const> destinations) {
  std::vector<ChannelState> states(outputs.size(), ChannelState(map));
  for_each_in_parallel(outputs.size(), [&](std::size_t d) {
    render_one(outputs[d].data(), timing, style, states[d], destinations[d]);
  });
}

Timing checked_timing(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map) {
  const Timing timing{steps, frame_count(steps, step_seconds, fps), step_seconds, fps,
                      step_seconds / kStepSeconds};
  for (std::size_t d = 0; d < outputs.size(); ++d) {
    try {
      check_outputs(outputs[d], steps, map);
    } catch (const InputError& error) {
      throw InputError(error.file(), "dancer " + std::to_string(d) + ": " + error.problem());
    }
  }
  return timing;
}

// The musical drive of `rhythm`, checked against the outputs' steps; none for `paper`.
std::optional<MusicalDrive> drive_for(const Motion& motion, const Rhythm& rhythm, std::size_t steps,
                                      double step_seconds) {
  if (motion.model == MotionModel::paper) return std::nullopt;
  if (rhythm.steps() != steps || rhythm.step_seconds != step_seconds)
    throw InputError(kMemory, "the song's rhythm has " + std::to_string(rhythm.steps()) +
                                  " steps, the dancers' outputs " + std::to_string(steps) +
                                  " (the musical model needs the rhythm of the same song)");
  try {
    return musical_drive(rhythm, motion.musical);
  } catch (const std::invalid_argument& error) {
    throw InputError(kMemory, error.what());
  }
}

Style style_of(const std::optional<MusicalDrive>& drive, const Motion& motion,
               double step_seconds) {
  if (!drive) return {};
  const double tau = motion.musical.output_smoothing;
  return {&*drive, tau > 0.0 ? std::exp(-step_seconds / tau) : 0.0};
}

void check_buffer(std::span<double> degrees, std::size_t dancers, const Timing& timing,
                  const ChannelMap& map) {
  if (degrees.size() == dancers * timing.frames * map.channels.size()) return;
  throw InputError(kMemory, "the angle buffer holds " + std::to_string(degrees.size()) +
                                " values, expected " + std::to_string(dancers) + " dancers x " +
                                std::to_string(timing.frames) + " frames x " +
                                std::to_string(map.channels.size()) + " channels");
}

}  // namespace

std::vector<Performance> perform_all(std::span<const std::span<const float>> outputs,
                                     std::size_t steps, double step_seconds, double fps,
                                     const ChannelMap& map) {
  return perform_all(outputs, steps, step_seconds, fps, map, Motion{}, Rhythm{});
}

std::vector<Performance> perform_all(std::span<const std::span<const float>> outputs,
                                     std::size_t steps, double step_seconds, double fps,
                                     const ChannelMap& map, const Motion& motion,
                                     const Rhythm& rhythm) {
  const Timing timing = checked_timing(outputs, steps, step_seconds, fps, map);
  const auto drive = drive_for(motion, rhythm, steps, step_seconds);
  std::vector<Performance> performances(outputs.size());
  std::vector<double*> destinations;
  for (Performance& performance : performances) {
    performance.frames = timing.frames;
    performance.channels = map.channels.size();
    performance.fps = fps;
    performance.degrees.resize(timing.frames * performance.channels);
    destinations.push_back(performance.degrees.data());
  }
  render_all(outputs, timing, map, style_of(drive, motion, step_seconds), destinations);
  return performances;
}

void perform_all_into(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map,
                      std::span<double> degrees) {
  perform_all_into(outputs, steps, step_seconds, fps, map, Motion{}, Rhythm{}, degrees);
}

void perform_all_into(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map, const Motion& motion,
                      const Rhythm& rhythm, std::span<double> degrees) {
  const Timing timing = checked_timing(outputs, steps, step_seconds, fps, map);
  check_buffer(degrees, outputs.size(), timing, map);
  const auto drive = drive_for(motion, rhythm, steps, step_seconds);
  const std::size_t per_dancer = timing.frames * map.channels.size();
  std::vector<double*> destinations;
  for (std::size_t d = 0; d < outputs.size(); ++d)
    destinations.push_back(degrees.data() + d * per_dancer);
  render_all(outputs, timing, map, style_of(drive, motion, step_seconds), destinations);
}

}  // namespace dancevo::motion
