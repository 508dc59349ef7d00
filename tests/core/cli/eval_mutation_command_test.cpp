// dancevo eval-mutation: the clip measure of the mutation power, as scripts read it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "command_fixture.hpp"

namespace dancevo::cli {
namespace {

class EvalMutationCommand : public CommandTest {};

TEST_F(EvalMutationCommand, PrintsTheRatioAtEachPower) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "3", "-o", path("pop.json")}).exit_code, 0);
  const auto run = dancevo({"eval-mutation", path("pop.json"), (kSamples / "demo_dnb.wav").string(),
                            "--power", "0.1", "1.0", "--rounds", "1", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto out = nlohmann::json::parse(run.output);
  EXPECT_EQ(out["motion"], "musical");
  EXPECT_EQ(out["clips"], 8);
  ASSERT_EQ(out["powers"].size(), 2u);
  EXPECT_EQ(out["powers"][0]["variants"], 20);
  EXPECT_EQ(out["powers"][0]["unrelated_pairs"], 66);
  const double low = out["powers"][0]["ratio"], high = out["powers"][1]["ratio"];
  EXPECT_GT(low, 0.0);
  EXPECT_GT(high, 2.0 * low);
  EXPECT_DOUBLE_EQ(out["powers"][0]["unrelated_degrees"].get<double>(),
                   out["powers"][1]["unrelated_degrees"].get<double>());
}

TEST_F(EvalMutationCommand, ASongOfAnotherKindIsRefusedNamingTheFile) {
  ASSERT_EQ(dancevo({"population", "new", "--seed", "3", "-o", path("pop.json")}).exit_code, 0);
  const auto run =
      dancevo({"eval-mutation", path("pop.json"), (kSamples / "demo_dnb.mid").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("pop.json: these dancers hear audio songs"), std::string::npos)
      << run.output;
  EXPECT_NE(dancevo({"eval-mutation", path("pop.json"), (kSamples / "demo_dnb.wav").string(),
                     "--power", "1.5"})
                .exit_code,
            0);
}

}  // namespace
}  // namespace dancevo::cli
