// The per-dancer summary: what each current dancer is made of and its parents.
#include "breeding/summary.hpp"

#include <gtest/gtest.h>

#include "breeding/new_population.hpp"

namespace dancevo::breeding {
namespace {

TEST(Summary, CountsGenesAndNamesParents) {
  auto population = new_population({.seed = 5, .kind = InputKind::midi}).population;
  auto dancers = summarize(population);
  for (const auto& dancer : dancers) {
    EXPECT_EQ(dancer.nodes, 39u);  // 4 inputs, the bias, 34 outputs
    EXPECT_EQ(dancer.connections, 170u);
    EXPECT_EQ(dancer.enabled_connections, 170u);
    EXPECT_TRUE(dancer.parents.empty());
  }
  population.crossover(1);
  dancers = summarize(population);
  EXPECT_EQ(dancers[1].parents, (std::vector<neat::SlotRef>{{0, 1}}));
  EXPECT_EQ(dancers[4].parents, (std::vector<neat::SlotRef>{{0, 1}, {0, 4}}));
  for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
    const auto& genome = population.dancer(slot).genome;
    EXPECT_EQ(dancers[slot].nodes, genome.nodes.size());
    EXPECT_EQ(dancers[slot].connections, genome.connections.size());
    EXPECT_EQ(dancers[slot].enabled_connections, genome.enabled_connection_count());
  }
}

}  // namespace
}  // namespace dancevo::breeding
