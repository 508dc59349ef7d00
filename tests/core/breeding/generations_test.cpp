// Back and Forward through the generation tree: back to the parent, forward to
// the newest child, neither past the ends.
#include "breeding/generations.hpp"

#include <gtest/gtest.h>

#include "breeding/new_population.hpp"

namespace dancevo::breeding {
namespace {

TEST(Generations, BackAndForwardFollowTheTree) {
  auto population = new_population({.seed = 3}).population;
  EXPECT_FALSE(go_back(population));  // the first generation has no parent
  EXPECT_EQ(newest_child(population), std::nullopt);
  EXPECT_FALSE(go_forward(population));
  population.mutate(0);  // generation 1
  population.mutate(1);  // generation 2, from 1
  EXPECT_TRUE(go_back(population));
  EXPECT_EQ(population.current_index(), 1u);
  EXPECT_TRUE(go_back(population));
  EXPECT_EQ(population.current_index(), 0u);
  population.crossover(2);  // generation 3: a second branch from 0
  ASSERT_TRUE(go_back(population));
  EXPECT_EQ(newest_child(population), 3u);  // the newest of generation 0's children
  EXPECT_TRUE(go_forward(population));
  EXPECT_EQ(population.current_index(), 3u);
  EXPECT_FALSE(go_forward(population));
  EXPECT_EQ(population.current_index(), 3u);
}

}  // namespace
}  // namespace dancevo::breeding
