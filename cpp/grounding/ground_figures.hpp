#pragma once
// Measuring a body on the floor, frame by frame, from positions sampled
// anywhere (Blender's evaluated mesh or bones, or the core's own posing): the
// figures of issue 12's aims (GROUNDING.md, "Figures"). The check anyone can
// run (tools/ground-check.sh) and the tests feed it; the grounding never reads it.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace dancevo::grounding {

struct FloorFigures {
  std::size_t frames = 0;
  // Share of frames whose lowest point is within [floor - below, floor + above].
  double on_floor = 0.0;
  double median_height = 0.0;  // of the lowest point above the floor, metres
  double deepest = 0.0;        // the lowest point's deepest reach below the floor (>= 0)
  double highest = 0.0;        // the lowest point's highest height above the floor
  // Horizontal speed (m/s) of the points within `above` of the floor on two
  // successive frames: the median over every such point and frame pair, and
  // how many there were.
  double median_slide = 0.0;
  std::size_t slide_samples = 0;
  // The root: the largest move from one frame to the next (metres) and the
  // largest change of its velocity from one frame to the next (m/s); 0 when
  // no root was given.
  double largest_root_step = 0.0;
  double largest_speed_change = 0.0;
  // Every point: the largest change of its velocity from one frame to the
  // next (m/s), and the share of frames where some point's changes by more
  // than kSnapSpeedChange: a limb snapping into or out of place (a dance's own
  // motor turns reverse joints at once too, so compare with the dance before
  // grounding).
  double largest_point_speed_change = 0.0;
  double snapping = 0.0;
};

// Half a metre a frame at 30 fps: a foot flung across the floor in a frame.
inline constexpr double kSnapSpeedChange = 15.0;

class FloorMeter {
 public:
  // InputError("<memory>", ...) unless fps > 0, below >= 0, above > 0, floor finite.
  FloorMeter(double fps, double floor, double above, double below);

  // One frame: points x 3 world positions (the same points every frame), and
  // the root's world position (3 values) or nothing.
  void add(std::span<const double> points, std::span<const double> root = {});

  FloorFigures figures() const;

 private:
  double fps_, floor_, above_, below_;
  std::size_t count_ = 0;
  std::vector<double> lowest_;
  std::vector<double> previous_, before_;  // the points a frame and two frames before
  std::size_t snapping_frames_ = 0;
  double largest_point_speed_change_ = 0.0;
  std::vector<double> slides_;
  std::vector<double> roots_;
};

}  // namespace dancevo::grounding
