#include "grounding/ground_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/errors.hpp"

namespace dancevo::grounding {

namespace {

const char* const kMemory = "<memory>";

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

}  // namespace

FloorMeter::FloorMeter(double fps, double floor, double above, double below)
    : fps_(fps), floor_(floor), above_(above), below_(below) {
  if (!(std::isfinite(fps) && fps > 0.0))
    throw InputError(kMemory, "fps must be a positive number");
  if (!std::isfinite(floor)) throw InputError(kMemory, "the floor height must be a number");
  if (!(std::isfinite(above) && above > 0.0))
    throw InputError(kMemory, "the band above the floor must be a positive number of metres");
  if (!(std::isfinite(below) && below >= 0.0))
    throw InputError(kMemory, "the band below the floor must be a number of metres >= 0");
}

void FloorMeter::add(std::span<const double> points, std::span<const double> root) {
  if (points.empty() || points.size() % 3 != 0)
    throw InputError(kMemory, "a frame's points must be a non-empty points x 3 array");
  if (!previous_.empty() && points.size() != previous_.size())
    throw InputError(kMemory, "frame " + std::to_string(lowest_.size()) + " has " +
                                  std::to_string(points.size() / 3) + " points, the first had " +
                                  std::to_string(previous_.size() / 3));
  if (!root.empty() && root.size() != 3)
    throw InputError(kMemory, "the root position must be 3 values");
  if (!roots_.empty() && root.empty())
    throw InputError(kMemory, "frame " + std::to_string(lowest_.size()) + " has no root position");
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 2; i < points.size(); i += 3) lowest = std::min(lowest, points[i]);
  if (!std::isfinite(lowest)) throw InputError(kMemory, "a point is not a number");
  if (!previous_.empty()) {
    const double contact = floor_ + above_;
    for (std::size_t i = 0; i < points.size(); i += 3)
      if (points[i + 2] <= contact && previous_[i + 2] <= contact)
        slides_.push_back(std::hypot(points[i] - previous_[i], points[i + 1] - previous_[i + 1]) *
                          fps_);
  }
  if (!before_.empty()) {
    double largest = 0.0;
    for (std::size_t i = 0; i < points.size(); i += 3)
      largest =
          std::max(largest, std::hypot(points[i] - 2.0 * previous_[i] + before_[i],
                                       points[i + 1] - 2.0 * previous_[i + 1] + before_[i + 1],
                                       points[i + 2] - 2.0 * previous_[i + 2] + before_[i + 2]) *
                                fps_);
    if (largest > kSnapSpeedChange) ++snapping_frames_;
    largest_point_speed_change_ = std::max(largest_point_speed_change_, largest);
  }
  before_.swap(previous_);
  previous_.assign(points.begin(), points.end());
  lowest_.push_back(lowest - floor_);
  roots_.insert(roots_.end(), root.begin(), root.end());
}

FloorFigures FloorMeter::figures() const {
  FloorFigures figures;
  figures.frames = lowest_.size();
  if (lowest_.empty()) return figures;
  const auto on = std::count_if(lowest_.begin(), lowest_.end(), [&](double height) {
    return height >= -below_ && height <= above_;
  });
  figures.on_floor = static_cast<double>(on) / static_cast<double>(lowest_.size());
  figures.median_height = median(lowest_);
  figures.deepest = std::max(0.0, -*std::min_element(lowest_.begin(), lowest_.end()));
  figures.highest = *std::max_element(lowest_.begin(), lowest_.end());
  figures.median_slide = median(slides_);
  figures.largest_point_speed_change = largest_point_speed_change_;
  if (lowest_.size() > 2)
    figures.snapping =
        static_cast<double>(snapping_frames_) / static_cast<double>(lowest_.size() - 2);
  figures.slide_samples = slides_.size();
  const std::size_t roots = roots_.size() / 3;
  double vx = 0.0, vy = 0.0, vz = 0.0;
  for (std::size_t f = 1; f < roots; ++f) {
    const double* p = roots_.data() + 3 * f;
    const double dx = p[0] - p[-3], dy = p[1] - p[-2], dz = p[2] - p[-1];
    figures.largest_root_step = std::max(figures.largest_root_step, std::hypot(dx, dy, dz));
    if (f > 1)
      figures.largest_speed_change =
          std::max(figures.largest_speed_change, std::hypot(dx - vx, dy - vy, dz - vz) * fps_);
    vx = dx, vy = dy, vz = dz;
  }
  return figures;
}

}  // namespace dancevo::grounding
