// The per-dancer summary (what each current dancer is made of and its parents)
// and the lineage (every generation, how it was bred, what was bred from it).
#include "breeding/summary.hpp"

#include <gtest/gtest.h>

#include "breeding/new_population.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"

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

TEST(Lineage, ShowsEveryBranchWithHowEachGenerationWasBred) {
  const auto& map = motion::humanoid_34();
  auto population = new_population({.seed = 5, .kind = InputKind::midi}).population;
  population.mutate(2, 0.3, motion::part_channels(map, "arms"));  // 1
  population.graft(0, motion::part_channels(map, "leg.L,head"));  // 2
  population.go_to(0);
  population.crossover(4);  // 3: a second branch from 0
  population.go_to(1);
  population.mutate(1);  // 4: a second branch from 1
  const auto tree = lineage(population, map);
  ASSERT_EQ(tree.size(), 5u);
  EXPECT_EQ(tree[0].breeding, neat::Breeding::random);
  EXPECT_EQ(tree[0].parent, std::nullopt);
  EXPECT_EQ(tree[0].children, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(tree[1].breeding, neat::Breeding::mutation);
  EXPECT_EQ(tree[1].pick, std::optional<std::size_t>(2));
  EXPECT_EQ(tree[1].power, std::optional<double>(0.3));
  EXPECT_EQ(tree[1].parts, "arms");
  EXPECT_EQ(tree[1].outputs, motion::part_channels(map, "arms"));
  EXPECT_EQ(tree[1].children, (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(tree[2].breeding, neat::Breeding::graft);
  EXPECT_EQ(tree[2].parts, "head,leg.L");
  EXPECT_TRUE(tree[2].children.empty());
  EXPECT_EQ(tree[3].breeding, neat::Breeding::crossover);
  EXPECT_EQ(tree[3].parent, std::optional<std::size_t>(0));
  EXPECT_EQ(tree[3].power, std::nullopt);
  EXPECT_EQ(tree[4].parts, "");  // the whole body
}

}  // namespace
}  // namespace dancevo::breeding
