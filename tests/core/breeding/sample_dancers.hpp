#pragma once
// Dancer files for the breeding tests, made by the library itself: standard
// dancers of each kind, and dancers for another body (another channel map with
// another output count), which are valid files that fit no humanoid population.
#include <cstdint>
#include <string>

#include "formats/dancer_file.hpp"
#include "formats/input_kinds.hpp"
#include "neat/population.hpp"

namespace dancevo::breeding::testing {

inline formats::DancerFile sample_dancer(InputKind kind, std::uint64_t seed = 1) {
  neat::Population population = neat::Population::random(kind, formats::dancer_shape(kind), seed);
  population.mutate(2, 0.7);
  nlohmann::json hearing = kind == InputKind::audio
                               ? nlohmann::json{{"preset", "paper"}, {"alpha", 0.25}}
                               : nlohmann::json::object();
  return formats::extract_dancer(population, 1, "Sample", hearing);
}

inline std::string sample_text(InputKind kind, std::uint64_t seed = 1) {
  return formats::format_dancer(sample_dancer(kind, seed));
}

// A valid dancer file for a body of `outputs` channels named "quadruped".
inline std::string other_body_text(InputKind kind, std::size_t outputs) {
  const neat::Population population =
      neat::Population::random(kind, {formats::standard_input_count(kind), outputs}, 3);
  formats::DancerFile dancer = formats::extract_dancer(population, 0, "Other body");
  dancer.channel_map = "quadruped";
  return formats::format_dancer(dancer);
}

}  // namespace dancevo::breeding::testing
