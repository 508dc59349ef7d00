#pragma once
// How dancers move with their song over a stretch of it: the song's loudness
// on top, then each dancer's joint speed (the mean over its channels of
// |d angle / dt|, degrees per second, measure/dance_figures.hpp), on one time
// axis, with the beats drawn as thin lines through every row. One sees at a
// glance whether the moves land on the beats, grow in the loud parts and stop
// in silence. `dancevo dance --png` and the add-on's Show Dance draw it.
#include <filesystem>
#include <span>
#include <string>

#include "common/rhythm.hpp"
#include "figures/picture.hpp"
#include "figures/stretch.hpp"
#include "motion/perform.hpp"

namespace dancevo::figures {

struct DancerTrace {
  std::string name;
  const motion::Performance* performance = nullptr;
};

// 1400 pixels wide; the height grows with the number of dancers. Throws
// std::invalid_argument for no dancers, a stretch outside the rhythm's steps,
// or performances of other lengths than the song.
Picture draw_dance_figure(const Rhythm& rhythm, std::span<const DancerTrace> dancers,
                          Stretch stretch, const std::string& title);

// The same as a PNG file, written atomically (InputError naming the file on failure).
void write_dance_figure_png(const std::filesystem::path& png, const Rhythm& rhythm,
                            std::span<const DancerTrace> dancers, Stretch stretch,
                            const std::string& title);

}  // namespace dancevo::figures
