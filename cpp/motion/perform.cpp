#include "motion/perform.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <sstream>
#include <system_error>
#include <thread>

#include "common/errors.hpp"
#include "common/input_matrix.hpp"
#include "motion/motor.hpp"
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
        phase(map.channels.size()),
        increment(map.channels.size(), 0.0) {
    for (std::size_t c = 0; c < map.channels.size(); ++c) {
      const Channel& channel = map.channels[c];
      middle[c] = channel.middle_degrees();
      half_range[c] = channel.half_range_degrees();
      lowest[c] = channel.min_degrees;
      highest[c] = channel.max_degrees;
      phase[c] = initial_phase(channel);
    }
  }

  std::vector<double> middle, half_range, lowest, highest;
  std::vector<double> phase;      // at the start of the current step
  std::vector<double> increment;  // phase gained over the whole current step
};

struct Timing {
  std::size_t steps = 0;
  std::size_t frames = 0;
  double step_seconds = 0.0;
  double fps = 0.0;
  double step_scale = 0.0;  // step_seconds / kStepSeconds: rates are per reference step
};

// Nearly all the time goes here, in the sine of every channel at every frame.
// On x86-64 Linux the compiler builds this loop three times (SSE2, AVX2 + FMA,
// AVX-512) and the loader picks the widest the processor has; elsewhere there is
// one portable build. Results differ between builds only in the last bits (FMA
// rounds once); on one machine they never depend on the frame rate.
#if defined(__x86_64__) && defined(__linux__) && defined(__has_attribute)
#if __has_attribute(target_clones)
#define DANCEVO_MOTION_WIDEST_VECTORS \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#endif
#ifndef DANCEVO_MOTION_WIDEST_VECTORS
#define DANCEVO_MOTION_WIDEST_VECTORS
#endif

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

  std::size_t step = 0;  // phase[] is the phase at the start of this step
  load_increments(step);
  const double step_total = static_cast<double>(timing.steps);
  for (std::size_t f = 0; f < timing.frames; ++f) {
    // Time and position are computed from f alone (never accumulated), so that
    // equal times at different frame rates give equal doubles.
    const double time = static_cast<double>(f) / timing.fps;
    const double position = time / timing.step_seconds;
    std::size_t target = timing.steps;
    double within = 0.0;
    if (position < step_total) {
      target = static_cast<std::size_t>(position);
      within = position - static_cast<double>(target);
    }
    while (step < target) {
      for (std::size_t c = 0; c < channels; ++c) phase[c] += increment[c];
      load_increments(++step);
    }
    double* const row = degrees + f * channels;
    for (std::size_t c = 0; c < channels; ++c) {
      const double angle =
          middle[c] + half_range[c] * detail::vectorizable_sine(phase[c] + within * increment[c]);
      row[c] = std::min(std::max(angle, lowest[c]), highest[c]);
    }
  }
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

// Renders several dancers, each into its own destination, on up to one thread
// per core. Everything that can fail (checks, allocation) happens before the
// workers start, so they cannot throw; if no thread can be started, the calling
// thread does all the work.
void render_all(std::span<const std::span<const float>> outputs, const Timing& timing,
                const ChannelMap& map, std::span<double* const> destinations) {
  std::vector<ChannelState> states(outputs.size(), ChannelState(map));
  std::atomic<std::size_t> next{0};
  const auto work = [&]() noexcept {
    for (std::size_t d = next++; d < outputs.size(); d = next++) {
      render(outputs[d].data(), timing, states[d], destinations[d]);
    }
  };
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t helpers =
      std::min(cores, outputs.size()) - std::min<std::size_t>(1, outputs.size());
  std::vector<std::jthread> threads;
  try {
    threads.reserve(helpers);
    for (std::size_t i = 0; i < helpers; ++i) threads.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer helpers than hoped; the work queue still gets done.
  } catch (const std::bad_alloc&) {
  }
  work();
}  // the jthreads join here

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

}  // namespace

std::vector<Performance> perform_all(std::span<const std::span<const float>> outputs,
                                     std::size_t steps, double step_seconds, double fps,
                                     const ChannelMap& map) {
  const Timing timing = checked_timing(outputs, steps, step_seconds, fps, map);
  std::vector<Performance> performances(outputs.size());
  std::vector<double*> destinations;
  for (Performance& performance : performances) {
    performance.frames = timing.frames;
    performance.channels = map.channels.size();
    performance.fps = fps;
    performance.degrees.resize(timing.frames * performance.channels);
    destinations.push_back(performance.degrees.data());
  }
  render_all(outputs, timing, map, destinations);
  return performances;
}

void perform_all_into(std::span<const std::span<const float>> outputs, std::size_t steps,
                      double step_seconds, double fps, const ChannelMap& map,
                      std::span<double> degrees) {
  const Timing timing = checked_timing(outputs, steps, step_seconds, fps, map);
  const std::size_t per_dancer = timing.frames * map.channels.size();
  if (degrees.size() != outputs.size() * per_dancer) {
    throw InputError(kMemory, "the angle buffer holds " + std::to_string(degrees.size()) +
                                  " values, expected " + std::to_string(outputs.size()) +
                                  " dancers x " + std::to_string(timing.frames) + " frames x " +
                                  std::to_string(map.channels.size()) + " channels");
  }
  std::vector<double*> destinations;
  for (std::size_t d = 0; d < outputs.size(); ++d)
    destinations.push_back(degrees.data() + d * per_dancer);
  render_all(outputs, timing, map, destinations);
}

}  // namespace dancevo::motion
