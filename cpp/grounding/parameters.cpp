#include "grounding/parameters.hpp"

#include <cmath>
#include <utility>

namespace dancevo::grounding {

Bend vertical_bend(const GroundingParameters& p, double fps) {
  return {p.max_fall_acceleration / (fps * fps), p.max_push_acceleration / (fps * fps)};
}

std::optional<std::string> find_grounding_problem(const GroundingParameters& p) {
  const std::pair<const char*, double> positive[] = {
      {"contact_band", p.contact_band},
      {"patch_height", p.patch_height},
      {"max_fall_acceleration", p.max_fall_acceleration},
      {"max_push_acceleration", p.max_push_acceleration},
      {"max_horizontal_acceleration", p.max_horizontal_acceleration},
      {"pull_seconds", p.pull_seconds},
  };
  for (const auto& [name, value] : positive)
    if (!(std::isfinite(value) && value > 0.0))
      return std::string(name) + " must be a finite number > 0";
  const std::pair<const char*, double> not_negative[] = {
      {"takeover_margin", p.takeover_margin},
      {"handover_seconds", p.handover_seconds},
      {"lane_radius", p.lane_radius},
      {"max_pull_speed", p.max_pull_speed},
      {"pull_acceleration", p.pull_acceleration},
      {"swing_clearance", p.swing_clearance},
      {"deepest_crouch", p.deepest_crouch},
      {"touch_gap", p.touch_gap},
      {"flip_seconds", p.flip_seconds},
      {"flip_return_degrees", p.flip_return_degrees},
  };
  for (const auto& [name, value] : not_negative)
    if (!(std::isfinite(value) && value >= 0.0))
      return std::string(name) + " must be a finite number >= 0";
  if (p.touch_rounds < 0) return "touch_rounds must be >= 0";
  if (!(p.planted_reach > 0.0 && p.planted_reach <= 1.0)) return "planted_reach must be in (0, 1]";
  if (!(std::isfinite(p.flip_degrees) && p.flip_degrees > p.flip_return_degrees))
    return "flip_degrees must be a finite number larger than flip_return_degrees";
  if (p.takeover_margin >= p.contact_band)
    return "takeover_margin must be smaller than contact_band";
  return std::nullopt;
}

}  // namespace dancevo::grounding
