// The list of every NEAT parameter (for_each_parameter) and the checks made
// from it: each field once, with a rule that fits its type, and each broken
// rule reported under the field's name.
#include "neat/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

namespace dancevo::neat {
namespace {

TEST(Parameters, EveryFieldIsListedOnceWithARuleThatFitsItsType) {
  NeatParameters parameters;
  std::set<std::string> names;
  std::size_t doubles = 0;
  for_each_parameter(parameters, [&](const ParameterField& field, auto& value) {
    EXPECT_TRUE(names.insert(field.full_name()).second) << field.full_name();
    using Value = std::remove_reference_t<decltype(value)>;
    if constexpr (std::is_same_v<Value, double>) {
      ++doubles;
      EXPECT_TRUE(field.rule == ParameterRule::probability || field.rule == ParameterRule::range)
          << field.full_name();
    } else if constexpr (std::is_same_v<Value, bool>) {
      EXPECT_EQ(field.rule, ParameterRule::flag) << field.full_name();
    } else {
      EXPECT_EQ(field.rule, ParameterRule::count) << field.full_name();
      EXPECT_GE(field.max, value) << field.full_name() << ": the default must be allowed";
    }
  });
  // Twelve of mutation, one of crossover, five of compatibility and the
  // initial weight range; sixteen of them are numbers with a rule to check.
  EXPECT_EQ(names.size(), 19u);
  EXPECT_EQ(doubles, 16u);
  EXPECT_TRUE(names.contains("mutation.power"));
  EXPECT_TRUE(names.contains("crossover.disabled_gene_stays_disabled"));
  EXPECT_TRUE(names.contains("initial_weight_range"));
}

TEST(Parameters, TheDefaultsAreUsable) {
  EXPECT_EQ(find_parameters_problem(NeatParameters{}), std::nullopt);
}

// Every probability and every range, broken on its own, is reported by name.
TEST(Parameters, EachBrokenRuleNamesItsField) {
  const NeatParameters defaults;
  std::size_t checked = 0;
  for_each_parameter(defaults, [&](const ParameterField& field, const auto& default_value) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(default_value)>, double>) {
      const bool probability = field.rule == ParameterRule::probability;
      for (const double bad :
           {probability ? 1.5 : -0.5, -1.0, std::numeric_limits<double>::quiet_NaN(),
            std::numeric_limits<double>::infinity()}) {
        NeatParameters broken = defaults;
        for_each_parameter(broken, [&](const ParameterField& other, auto& value) {
          if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, double>)
            if (other.full_name() == field.full_name()) value = bad;
        });
        const auto problem = find_parameters_problem(broken);
        ASSERT_TRUE(problem.has_value()) << field.full_name() << " = " << bad;
        EXPECT_EQ(*problem, field.full_name() + (probability ? " must be between 0 and 1"
                                                             : " must be a finite number >= 0"));
      }
      ++checked;
    }
  });
  EXPECT_EQ(checked, 16u);
}

// With two problems, the probability is reported first (as before the list).
TEST(Parameters, ProbabilitiesAreCheckedBeforeRanges) {
  NeatParameters parameters;
  parameters.mutation.perturbation_range = -1.0;
  parameters.crossover.disabled_gene_stays_disabled = 2.0;
  EXPECT_EQ(find_parameters_problem(parameters),
            "crossover.disabled_gene_stays_disabled must be between 0 and 1");
}

}  // namespace
}  // namespace dancevo::neat
