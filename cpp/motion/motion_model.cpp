#include "motion/motion_model.hpp"

#include <cmath>
#include <cstdio>

namespace dancevo::motion {

std::string_view motion_model_name(MotionModel model) noexcept {
  return model == MotionModel::musical ? "musical" : "paper";
}

std::optional<MotionModel> motion_model_from_name(std::string_view name) noexcept {
  if (name == "paper") return MotionModel::paper;
  if (name == "musical") return MotionModel::musical;
  return std::nullopt;
}

std::optional<std::string> find_musical_problem(const MusicalParameters& p) {
  struct Rule {
    const char* name;
    double value, low, high;
  };
  const Rule rules[] = {
      {"phase_per_beat", p.phase_per_beat, 0.0, 100.0},
      {"shortest_beat", p.shortest_beat, 0.05, 10.0},
      {"longest_beat", p.longest_beat, 0.05, 10.0},
      {"accent_floor", p.accent_floor, 0.0, 1.0},
      {"accent_peak", p.accent_peak, 0.01, 1.0},
      {"accent_longest", p.accent_longest, 0.05, 10.0},
      {"loudness_window", p.loudness_window, 0.0, 10.0},
      {"silence_below_db", p.silence_below_db, -120.0, 0.0},
      {"quiet_percentile", p.quiet_percentile, 0.0, 100.0},
      {"loud_percentile", p.loud_percentile, 0.0, 100.0},
      {"min_dynamic_range_db", p.min_dynamic_range_db, 0.1, 120.0},
      {"quiet_drive", p.quiet_drive, 0.0, 1.0},
      {"loudest_drive", p.loudest_drive, 1.0, 10.0},
      {"output_smoothing", p.output_smoothing, 0.0, 10.0},
      {"quiet_reach", p.quiet_reach, 0.0, 1.0},
      {"loud_reach", p.loud_reach, 0.0, 1.0},
      {"reach_window", p.reach_window, 0.0, 60.0},
  };
  for (const Rule& rule : rules) {
    if (!(std::isfinite(rule.value) && rule.value >= rule.low && rule.value <= rule.high)) {
      char text[160];
      std::snprintf(text, sizeof(text), "%s must be a number in [%g, %g]", rule.name, rule.low,
                    rule.high);
      return std::string(text);
    }
  }
  if (p.shortest_beat > p.longest_beat)
    return std::string("shortest_beat must not exceed longest_beat");
  if (p.quiet_percentile >= p.loud_percentile)
    return std::string("quiet_percentile must be below loud_percentile");
  if (p.quiet_reach > p.loud_reach) return std::string("quiet_reach must not exceed loud_reach");
  return std::nullopt;
}

}  // namespace dancevo::motion
