#include "neat/parameters.hpp"

#include <cmath>
#include <type_traits>

namespace dancevo::neat {

namespace {

bool is_probability(double value) { return std::isfinite(value) && value >= 0.0 && value <= 1.0; }
bool is_range(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

std::optional<std::string> find_parameters_problem(const NeatParameters& parameters) {
  std::optional<std::string> problem;
  for (const ParameterRule rule : {ParameterRule::probability, ParameterRule::range}) {
    for_each_parameter(parameters, [&](const ParameterField& field, const auto& value) {
      if (problem || field.rule != rule) return;
      if constexpr (std::is_same_v<std::remove_cvref_t<decltype(value)>, double>) {
        if (rule == ParameterRule::probability && !is_probability(value))
          problem = field.full_name() + " must be between 0 and 1";
        if (rule == ParameterRule::range && !is_range(value))
          problem = field.full_name() + " must be a finite number >= 0";
      }
    });
  }
  return problem;
}

}  // namespace dancevo::neat
