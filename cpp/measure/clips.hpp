#pragma once
// Short clips of a song, each to be danced on its own from the rest pose. The
// mutation measure (mutation_distance.hpp) compares dancers on clips rather
// than on the whole song: a joint's phase integrates its speed, so two dancers
// whose speeds differ a little drift apart over a minute and look unrelated
// in their angles although they move alike. From the rest pose, a few seconds
// show how a dancer answers the music before any drift can hide it.
#include <cstddef>
#include <vector>

#include "common/input_matrix.hpp"
#include "common/rhythm.hpp"

namespace dancevo::measure {

inline constexpr std::size_t kClipCount = 8;
inline constexpr double kClipSeconds = 3.0;

// A stretch of a song as a song of its own: its inputs, and its rhythm with
// the beats moved to the clip's clock (an empty rhythm stays empty).
struct Clip {
  InputMatrix inputs;
  Rhythm rhythm;
};

// `count` clips of `seconds` (rounded to whole network steps), centred in
// `count` equal parts of the song, so they sample all of it. `rhythm` is the
// song's (Rhythm{} for a dancer that ignores it) and has as many steps as
// `inputs`, or none. Throws std::invalid_argument for no clips, a clip of no
// steps, a rhythm of another length, or a song shorter than one clip.
std::vector<Clip> cut_clips(const InputMatrix& inputs, const Rhythm& rhythm,
                            std::size_t count = kClipCount, double seconds = kClipSeconds);

}  // namespace dancevo::measure
