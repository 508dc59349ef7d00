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

std::span<const MusicalField> musical_parameter_fields() noexcept {
  using P = MusicalParameters;
  static constexpr MusicalField fields[] = {
      {"phase_per_beat", &P::phase_per_beat, 0.0, 100.0},
      {"shortest_beat", &P::shortest_beat, 0.05, 10.0},
      {"longest_beat", &P::longest_beat, 0.05, 10.0},
      {"accent_floor", &P::accent_floor, 0.0, 1.0},
      {"accent_peak", &P::accent_peak, 0.01, 1.0},
      {"accent_longest", &P::accent_longest, 0.05, 10.0},
      {"loudness_window", &P::loudness_window, 0.0, 10.0},
      {"silence_below_db", &P::silence_below_db, -120.0, 0.0},
      {"quiet_percentile", &P::quiet_percentile, 0.0, 100.0},
      {"loud_percentile", &P::loud_percentile, 0.0, 100.0},
      {"min_dynamic_range_db", &P::min_dynamic_range_db, 0.1, 120.0},
      {"quiet_drive", &P::quiet_drive, 0.0, 1.0},
      {"loudest_drive", &P::loudest_drive, 1.0, 10.0},
      {"output_smoothing", &P::output_smoothing, 0.0, 10.0},
      {"quiet_reach", &P::quiet_reach, 0.0, 1.0},
      {"loud_reach", &P::loud_reach, 0.0, 1.0},
      {"reach_window", &P::reach_window, 0.0, 60.0},
  };
  return fields;
}

std::optional<std::string> find_musical_problem(const MusicalParameters& p) {
  for (const MusicalField& field : musical_parameter_fields()) {
    const double value = p.*field.member;
    if (!(std::isfinite(value) && value >= field.low && value <= field.high)) {
      char text[160];
      std::snprintf(text, sizeof(text), "%s must be a number in [%g, %g]", field.name, field.low,
                    field.high);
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
