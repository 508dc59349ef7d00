// The generator must give the same numbers everywhere: known answers from an
// independent implementation (a few lines of Python written from the published
// algorithm), plus statistical checks of the hand-written distributions.
#include "neat/random.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "neat/portable_math.hpp"

namespace dancevo::neat {
namespace {

TEST(Random, SeedsThroughSplitmix64) {
  // splitmix64's first output for seed 0 is the algorithm's published value.
  EXPECT_EQ(Random(0).state()[0], 0xe220a8397b1dcdafULL);
  const Random::State expected{0xbdd732262feb6e95ULL, 0x28efe333b266f103ULL, 0x47526757130f9f52ULL,
                               0x581ce1ff0e4ae394ULL};
  EXPECT_EQ(Random(42).state(), expected);
}

TEST(Random, MatchesAnIndependentXoshiro256StarStar) {
  Random random(42);
  EXPECT_EQ(random.next_u64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(random.next_u64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(random.next_u64(), 0xae17533239e499a1ULL);
  EXPECT_EQ(random.uniform(), 0.9246929453253876);  // top 53 bits of the 4th output
}

TEST(Random, StateRestoresExactly) {
  Random a(7);
  for (int i = 0; i < 10; ++i) a.next_u64();
  Random b = Random::from_state(a.state());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  EXPECT_THROW(Random::from_state(Random::State{}), std::invalid_argument);
}

TEST(Random, UniformStaysInItsRange) {
  Random random(1);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean 1/2, standard error 1/sqrt(12 n) ~ 0.0009: five of them.
  EXPECT_NEAR(sum / n, 0.5, 0.0046);
}

TEST(Random, BelowIsUniformAndInRange) {
  Random random(3);
  const std::size_t k = 7;
  std::vector<int> counts(k, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const std::size_t value = random.below(k);
    ASSERT_LT(value, k);
    ++counts[value];
  }
  // Chi-square with 6 degrees of freedom: 22.46 is the 0.999 quantile.
  double chi2 = 0.0;
  for (const int c : counts) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
  EXPECT_EQ(random.below(1), 0u);
  EXPECT_THROW(random.below(0), std::invalid_argument);
}

TEST(Random, BelowHandlesHugeRanges) {
  // Near 2^64 the rejection zone is almost half the draws: the answer must
  // still come out below the count.
  Random random(5);
  const std::size_t huge = (std::numeric_limits<std::size_t>::max() / 2) + 3;
  for (int i = 0; i < 1000; ++i) ASSERT_LT(random.below(huge), huge);
}

TEST(Random, GaussianHasUnitVariance) {
  Random random(11);
  const int n = 200000;
  double sum = 0.0;
  double squares = 0.0;
  int beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double g = random.gaussian();
    sum += g;
    squares += g * g;
    if (std::abs(g) > 2.0) ++beyond_two;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n - mean * mean, 1.0, 5.0 * std::sqrt(2.0 / n));
  // P(|Z| > 2) = 0.0455.
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 5.0 * std::sqrt(0.0455 * 0.9545 / n));
}

TEST(Random, ChanceFollowsItsProbability) {
  Random random(13);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += random.chance(0.25) ? 1 : 0;
  EXPECT_NEAR(hits / 100000.0, 0.25, 5.0 * std::sqrt(0.25 * 0.75 / 100000));
  EXPECT_FALSE(random.chance(0.0));
  EXPECT_TRUE(random.chance(1.0));
}

TEST(PortableLog, AgreesWithTheLibraryWithinTwoUlp) {
  Random random(17);
  for (int i = 0; i < 100000; ++i) {
    // Values spread over many binades, as radius^2 in the polar method.
    const double x = std::ldexp(0.5 + 0.5 * random.uniform(), -static_cast<int>(random.below(60)));
    const double expected = std::log(x);
    const double ulp = std::abs(std::nextafter(expected, 0.0) - expected);
    ASSERT_LE(std::abs(portable_log(x) - expected), 2.0 * ulp + 1e-300) << x;
  }
  EXPECT_EQ(portable_log(1.0), 0.0);
  EXPECT_NEAR(portable_log(2.0), 0.69314718055994530942, 1e-16);
}

}  // namespace
}  // namespace dancevo::neat
