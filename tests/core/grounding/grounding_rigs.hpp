#pragma once
// What the grounding tests share: the dancer's body and its own bone map, its
// body mesh at rest (tests/data/grounding/dancer_body.csv, made from the add-on's
// mesh), synthetic dances set channel by channel, and the posed world points
// of a grounded dance, to measure the way Blender would.
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "grounding/ground_figures.hpp"
#include "grounding/grounder.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::grounding::rigs {

inline const motion::ChannelMap& body() { return motion::humanoid_34(); }

inline motion::BoneMap dancer_map() {
  return motion::parse_bone_map(motion::bone_map_preset_json("dancer"), "dancer", body());
}

// The add-on's body mesh of the dancer at rest, one point per vertex.
inline std::vector<BodyPoint> dancer_mesh(const RestSkeleton& skeleton) {
  std::ifstream in(std::string(DANCEVO_TEST_DATA) + "/grounding/dancer_body.csv");
  if (!in) throw std::runtime_error("cannot read tests/data/grounding/dancer_body.csv");
  std::string line;
  std::getline(in, line);  // bone,x,y,z
  std::vector<BodyPoint> points;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string bone, x, y, z;
    std::getline(fields, bone, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    std::getline(fields, z, ',');
    points.push_back({*skeleton.index(bone), {std::stod(x), std::stod(y), std::stod(z)}});
  }
  return points;
}

// frames x 34 degrees: `pose(f, set)` sets channels by name (the rest stay 0).
using SetChannel = std::function<void(const std::string&, double)>;
inline std::vector<double> dance(std::size_t frames,
                                 const std::function<void(std::size_t, const SetChannel&)>& pose) {
  std::vector<double> degrees(frames * motion::kChannelCount, 0.0);
  for (std::size_t f = 0; f < frames; ++f)
    pose(f, [&](const std::string& channel, double value) {
      const auto c = body().channel_index(channel);
      if (!c) throw std::invalid_argument("no channel " + channel);
      degrees[f * motion::kChannelCount + *c] = value;
    });
  return degrees;
}

// 0 to 1 and back, smoothly, over `period` frames.
inline double swing(std::size_t f, double period) {
  return 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(f) / period);
}

// Every point of a grounded dance in the world, frame by frame (frames x points x 3).
// The dance posed is the planted one, path.degrees; `degrees` only checks that
// the path is this dance's.
inline std::vector<double> grounded_points(const Grounder& grounder,
                                           const std::vector<double>& degrees,
                                           const RootPath& path) {
  if (path.degrees.size() != degrees.size()) throw std::invalid_argument("not this dance's path");
  const std::size_t points = grounder.body().point_count();
  std::vector<double> out(path.frames * points * 3);
  Body::Pose pose;
  for (std::size_t f = 0; f < path.frames; ++f) {
    grounder.body().pose(path.degrees.data() + f * motion::kChannelCount, pose);
    const Vec3 move{path.translation[3 * f], path.translation[3 * f + 1],
                    path.translation[3 * f + 2]};
    grounder.body().world_points(pose, move,
                                 std::span<double>(out.data() + f * points * 3, points * 3));
  }
  return out;
}

// The figures of a grounded dance as the Blender check measures them.
inline FloorFigures figures_of(const Grounder& grounder, const std::vector<double>& degrees,
                               const RootPath& path, double fps, double above = 0.02) {
  const std::size_t points = grounder.body().point_count();
  const std::vector<double> world = grounded_points(grounder, degrees, path);
  FloorMeter meter(fps, grounder.body().floor(), above, 0.01);
  for (std::size_t f = 0; f < path.frames; ++f)
    meter.add(std::span<const double>(world.data() + f * points * 3, points * 3),
              std::span<const double>(path.translation.data() + 3 * f, 3));
  return meter.figures();
}

}  // namespace dancevo::grounding::rigs
