#include "measure/clips.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dancevo::measure {

namespace {

Clip cut(const InputMatrix& inputs, const Rhythm& rhythm, std::size_t first, std::size_t steps) {
  Clip clip;
  clip.inputs.kind = inputs.kind;
  clip.inputs.step_seconds = inputs.step_seconds;
  clip.inputs.names = inputs.names;
  const std::size_t width = inputs.channels();
  clip.inputs.values.assign(
      inputs.values.begin() + static_cast<std::ptrdiff_t>(first * width),
      inputs.values.begin() + static_cast<std::ptrdiff_t>((first + steps) * width));
  clip.rhythm.step_seconds = rhythm.step_seconds;
  clip.rhythm.beat_source = rhythm.beat_source;
  if (rhythm.steps() == 0) return clip;
  clip.rhythm.level_db.assign(rhythm.level_db.begin() + static_cast<std::ptrdiff_t>(first),
                              rhythm.level_db.begin() + static_cast<std::ptrdiff_t>(first + steps));
  const double from = static_cast<double>(first) * rhythm.step_seconds;
  const double to = static_cast<double>(first + steps) * rhythm.step_seconds;
  for (const double beat : rhythm.beats)
    if (beat >= from && beat < to) clip.rhythm.beats.push_back(beat - from);
  return clip;
}

}  // namespace

std::vector<Clip> cut_clips(const InputMatrix& inputs, const Rhythm& rhythm, std::size_t count,
                            double seconds) {
  if (count == 0) throw std::invalid_argument("at least one clip is needed");
  const double steps_wanted = std::round(seconds / inputs.step_seconds);
  if (!(steps_wanted >= 1.0)) throw std::invalid_argument("a clip must last at least one step");
  const auto clip_steps = static_cast<std::size_t>(steps_wanted);
  if (rhythm.steps() != 0 && rhythm.steps() != inputs.steps())
    throw std::invalid_argument("the rhythm has " + std::to_string(rhythm.steps()) +
                                " steps, the song " + std::to_string(inputs.steps()));
  const std::size_t steps = inputs.steps();
  if (steps < clip_steps)
    throw std::invalid_argument("the song lasts " + std::to_string(inputs.seconds()) +
                                " s, shorter than one clip of " + std::to_string(seconds) + " s");
  std::vector<Clip> clips;
  for (std::size_t k = 0; k < count; ++k) {
    // The centre of part k, then the clip around it, kept inside the song.
    const double centre =
        (static_cast<double>(k) + 0.5) * static_cast<double>(steps) / static_cast<double>(count);
    const double start = std::floor(centre - 0.5 * static_cast<double>(clip_steps));
    const auto first =
        static_cast<std::size_t>(std::clamp(start, 0.0, static_cast<double>(steps - clip_steps)));
    clips.push_back(cut(inputs, rhythm, first, clip_steps));
  }
  return clips;
}

}  // namespace dancevo::measure
