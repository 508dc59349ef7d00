// The floor figures, on points whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/errors.hpp"
#include "grounding/ground_figures.hpp"

namespace dancevo::grounding {
namespace {

TEST(GroundingFigures, KnownPoints) {
  // Two points: a sole sliding at 0.3 m/s on the floor, and a hand far above.
  // Frame 3 the body floats 5 cm, frame 4 it sinks 2 cm.
  FloorMeter meter(30.0, 0.0, 0.02, 0.01);
  const double heights[] = {0.0, 0.001, 0.0, 0.05, -0.02, 0.0};
  for (std::size_t f = 0; f < 6; ++f) {
    const double x = 0.01 * static_cast<double>(f);
    const std::vector<double> points{x, 0.0, heights[f], 0.0, 0.0, 1.5};
    const std::vector<double> root{0.0, 0.0, 0.001 * static_cast<double>(f * f)};
    meter.add(points, root);
  }
  const FloorFigures figures = meter.figures();
  EXPECT_EQ(figures.frames, 6u);
  EXPECT_NEAR(figures.on_floor, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(figures.deepest, 0.02, 1e-12);
  EXPECT_NEAR(figures.highest, 0.05, 1e-12);
  EXPECT_NEAR(figures.median_height, 0.0, 1e-12);  // of 0, 0.001, 0, 0.05, -0.02, 0
  // Contact on both frames: 0-1, 1-2, 4-5 (frame 3 floats; 3-4 is not both).
  EXPECT_EQ(figures.slide_samples, 3u);
  EXPECT_NEAR(figures.median_slide, 0.3, 1e-9);
  // The root: z = 0.001 f^2 moves 0.009 m in its last frame and its speed
  // grows by 0.002 m per frame, 0.06 m/s.
  EXPECT_NEAR(figures.largest_root_step, 0.009, 1e-12);
  EXPECT_NEAR(figures.largest_speed_change, 0.06, 1e-9);
  // The sole's height kinks most from frame 2 to 4 (0.05 -> -0.02 -> 0 after
  // 0 -> 0.05): its velocity changes by 0.12 m in a frame, 3.6 m/s; no snap.
  EXPECT_NEAR(figures.largest_point_speed_change, 3.6, 1e-9);
  EXPECT_EQ(figures.snapping, 0.0);
}

TEST(GroundingFigures, Snapping) {
  // A foot standing still, then flung across the floor at 0.6 m a frame (18
  // m/s): its velocity jumps once, over kSnapSpeedChange, in one of the three
  // frames with a frame either side; a hand moving steadily never snaps.
  FloorMeter meter(30.0, 0.0, 0.02, 0.01);
  const double foot[] = {0.0, 0.0, 0.0, 0.6, 1.2};
  for (std::size_t f = 0; f < 5; ++f) {
    const double hand = 0.1 * static_cast<double>(f);
    meter.add(std::vector<double>{foot[f], 0.0, 0.0, hand, 0.0, 1.5});
  }
  const FloorFigures figures = meter.figures();
  EXPECT_NEAR(figures.largest_point_speed_change, 18.0, 1e-9);
  EXPECT_NEAR(figures.snapping, 1.0 / 3.0, 1e-12);
  EXPECT_GT(figures.largest_point_speed_change, kSnapSpeedChange);
}

TEST(GroundingFigures, BadInput) {
  EXPECT_THROW(FloorMeter(0.0, 0.0, 0.02, 0.01), InputError);
  EXPECT_THROW(FloorMeter(30.0, 0.0, 0.0, 0.01), InputError);
  FloorMeter meter(30.0, 0.0, 0.02, 0.01);
  EXPECT_THROW(meter.add(std::vector<double>{1.0, 2.0}), InputError);
  meter.add(std::vector<double>{0.0, 0.0, 0.0});
  EXPECT_THROW(meter.add(std::vector<double>{0.0, 0.0, 0.0, 1.0, 1.0, 1.0}), InputError);
  EXPECT_THROW(meter.add(std::vector<double>{0.0, 0.0, std::nan("")}), InputError);
}

}  // namespace
}  // namespace dancevo::grounding
