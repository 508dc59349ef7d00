#include "neat/crossover.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "neat/compatibility.hpp"
#include "neat/mutation.hpp"
#include "neat/speciation.hpp"

namespace dancevo::neat {
namespace {

// Two small parents (one input, one output, hidden nodes), numbered by hand in
// the spirit of the paper's figure 4:
//   chosen: innovations 0 1 2 3 5 8      other: innovations 0 1 3 6 9
// so 0, 1 and 3 match, 2, 5, 6 and 8 are disjoint and 9 is excess.
Genome parent_chosen() {
  Genome g;
  g.nodes = {{0, NodeKind::input},
             {1, NodeKind::bias},
             {2, NodeKind::output},
             {3, NodeKind::hidden},
             {4, NodeKind::hidden}};
  g.connections = {{0, 0, 2, 0.1, true},  {1, 1, 2, 0.2, true}, {2, 0, 3, 0.3, true},
                   {3, 3, 2, 0.4, false}, {5, 3, 3, 0.5, true}, {8, 2, 3, 0.8, true}};
  return g;
}

Genome parent_other() {
  Genome g;
  g.nodes = {{0, NodeKind::input},
             {1, NodeKind::bias},
             {2, NodeKind::output},
             {3, NodeKind::hidden},
             {5, NodeKind::hidden}};
  g.connections = {{0, 0, 2, -0.1, true},
                   {1, 1, 2, -0.2, false},
                   {3, 3, 2, -0.4, true},
                   {6, 0, 5, -0.6, true},
                   {9, 5, 2, -0.9, true}};
  return g;
}

TEST(Crossover, WithItselfGivesItselfBack) {
  Random random(1);
  Genome g = minimal_genome({16, 34}, random, 1.0);
  InnovationHistory history(GenomeShape{16, 34});
  for (int i = 0; i < 30; ++i) mutate(g, history, random, MutationParameters{});
  toggle_enable(g, random);  // some genes disabled in both "parents"
  for (int trial = 0; trial < 20; ++trial) {
    EXPECT_EQ(crossover(g, g, random, CrossoverParameters{}), g);
  }
}

TEST(Crossover, AlignsGenesByInnovation) {
  const Genome chosen = parent_chosen();
  const Genome other = parent_other();
  Random random(2);
  int weights_from_other = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    const Genome child = crossover(chosen, other, random, CrossoverParameters{});
    ASSERT_FALSE(find_genome_problem(child));
    // The chosen parent's structure exactly: its innovations and nodes.
    EXPECT_EQ(child.nodes, chosen.nodes);
    ASSERT_EQ(child.connections.size(), chosen.connections.size());
    for (std::size_t i = 0; i < child.connections.size(); ++i) {
      const auto& c = child.connections[i];
      const auto& mine = chosen.connections[i];
      EXPECT_EQ(c.innovation, mine.innovation);
      EXPECT_EQ(c.source, mine.source);
      EXPECT_EQ(c.target, mine.target);
      const bool matching = c.innovation == 0 || c.innovation == 1 || c.innovation == 3;
      if (!matching) {
        EXPECT_EQ(c, mine);  // disjoint and excess genes: the chosen parent's
      } else {
        EXPECT_TRUE(c.weight == mine.weight || c.weight == -mine.weight);
        if (c.innovation == 0) {
          weights_from_other += c.weight < 0 ? 1 : 0;
          EXPECT_TRUE(c.enabled);  // enabled in both
        }
      }
    }
  }
  // Matching genes come from either parent with equal chance.
  EXPECT_NEAR(weights_from_other / static_cast<double>(trials), 0.5,
              5.0 * std::sqrt(0.25 / trials));
}

TEST(Crossover, GeneDisabledInOneParentStaysDisabledThreeTimesInFour) {
  const Genome chosen = parent_chosen();  // innovation 3 disabled here
  const Genome other = parent_other();    // innovation 1 disabled here
  Random random(3);
  int disabled3 = 0;
  int disabled1 = 0;
  const int trials = 4000;
  for (int trial = 0; trial < trials; ++trial) {
    const Genome child = crossover(chosen, other, random, CrossoverParameters{});
    disabled1 += child.connections[1].enabled ? 0 : 1;
    disabled3 += child.connections[3].enabled ? 0 : 1;
  }
  const double bound = 5.0 * std::sqrt(0.75 * 0.25 / trials);
  EXPECT_NEAR(disabled1 / static_cast<double>(trials), 0.75, bound);
  EXPECT_NEAR(disabled3 / static_cast<double>(trials), 0.75, bound);
}

TEST(Crossover, RejectsParentsOfDifferentShapes) {
  Random random(4);
  const Genome audio = minimal_genome({16, 34}, random, 1.0);
  const Genome midi = minimal_genome({4, 34}, random, 1.0);
  EXPECT_THROW(crossover(audio, midi, random, CrossoverParameters{}), std::invalid_argument);
}

TEST(Compatibility, CountsExcessDisjointAndWeights) {
  const Genome a = parent_chosen();  // innovations 0 1 2 3 5 8
  const Genome b = parent_other();   // innovations 0 1 3 6 9
  const GeneAlignment alignment = align_genes(a, b);
  EXPECT_EQ(alignment.matching, 3u);  // 0 1 3
  EXPECT_EQ(alignment.disjoint, 4u);  // 2 5 6 8 (all below the other's last)
  EXPECT_EQ(alignment.excess, 1u);    // 9, beyond a's last (8)
  EXPECT_NEAR(alignment.mean_weight_difference, (0.2 + 0.4 + 0.8) / 3.0, 1e-15);
  CompatibilityParameters p;  // c1 = c2 = 1, c3 = 0.4; both small: N = 1
  EXPECT_NEAR(compatibility_distance(a, b, p), 1.0 + 4.0 + 0.4 * (1.4 / 3.0), 1e-12);
  EXPECT_NEAR(compatibility_distance(b, a, p), compatibility_distance(a, b, p), 1e-15);
  EXPECT_EQ(compatibility_distance(a, a, p), 0.0);
  p.small_genome_genes = 1;  // now N = 6, the larger gene count
  EXPECT_NEAR(compatibility_distance(a, b, p), 1.0 / 6 + 4.0 / 6 + 0.4 * (1.4 / 3.0), 1e-12);
}

TEST(Speciation, GroupsByDistance) {
  Random random(5);
  const Genome a = minimal_genome({4, 34}, random, 1.0);
  Genome near_a = a;
  near_a.connections[0].weight += 0.01;
  Genome b = a;  // same structure, weights 10 apart: 0.4 * 10 > threshold 3
  for (auto& c : b.connections) c.weight += 10.0;
  const std::vector<Genome> genomes{a, b, near_a};
  std::size_t next_id = 0;
  auto species = speciate(genomes, {}, CompatibilityParameters{}, next_id);
  ASSERT_EQ(species.size(), 2u);
  EXPECT_EQ(species[0].members, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(species[1].members, (std::vector<std::size_t>{1}));
  EXPECT_EQ(next_id, 2u);
  // Next generation: only b-like genomes remain; the a species disappears.
  choose_representatives(species, genomes, random);
  const std::vector<Genome> later{b};
  species = speciate(later, species, CompatibilityParameters{}, next_id);
  ASSERT_EQ(species.size(), 1u);
  EXPECT_EQ(species[0].id, 1u);
  const std::vector<double> fitness{3.0, 5.0, 1.0};
  std::size_t id = 0;
  const auto grouped = speciate(genomes, {}, CompatibilityParameters{}, id);
  EXPECT_EQ(shared_fitness(fitness, grouped), (std::vector<double>{1.5, 5.0, 0.5}));
}

}  // namespace
}  // namespace dancevo::neat
