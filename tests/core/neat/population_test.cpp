#include "neat/population.hpp"

#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "neat/network.hpp"

namespace dancevo::neat {
namespace {

const GenomeShape kAudio{16, 34};

Population grown(std::uint64_t seed, int generations) {
  Population population = Population::random(InputKind::audio, kAudio, seed);
  for (int g = 0; g < generations; ++g) {
    if (g % 3 == 2) {
      population.crossover(static_cast<std::size_t>(g % 5));
    } else {
      population.mutate(static_cast<std::size_t>((g * 2) % 5));
    }
  }
  return population;
}

TEST(Population, StartsWithFiveRandomMinimalDancers) {
  const Population population = Population::random(InputKind::audio, kAudio, 1);
  ASSERT_EQ(population.generation_count(), 1u);
  const Generation& first = population.current();
  EXPECT_EQ(first.breeding, Breeding::random);
  EXPECT_FALSE(first.parent);
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    EXPECT_EQ(first.dancers[s].genome.connections.size(), 578u);
    EXPECT_TRUE(first.dancers[s].parents.empty());
    if (s > 0) {
      EXPECT_NE(first.dancers[s].genome, first.dancers[0].genome);
    }
  }
}

TEST(Population, MutateKeepsThePickAndReplacesTheRest) {
  Population population = Population::random(InputKind::audio, kAudio, 2);
  const Genome picked = population.dancer(3).genome;
  const Generation& next = population.mutate(3, 0.7);
  EXPECT_EQ(population.current_index(), 1u);
  EXPECT_EQ(next.parent, std::optional<std::size_t>(0));
  EXPECT_EQ(next.breeding, Breeding::mutation);
  EXPECT_EQ(next.pick, std::optional<std::size_t>(3));
  EXPECT_EQ(next.power, std::optional<double>(0.7));
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    const Dancer& d = next.dancers[s];
    EXPECT_EQ(d.parents, (std::vector<SlotRef>{{0, 3}}));
    if (s == 3) {
      EXPECT_EQ(d.genome, picked);
    } else {
      EXPECT_NE(d.genome, picked);  // a mutant always differs
    }
  }
}

TEST(Population, CrossoverBreedsThePickWithEachOther) {
  Population population = grown(3, 4);
  const Generation before = population.current();
  const std::size_t g = population.current_index();
  const Generation& next = population.crossover(1);
  EXPECT_EQ(next.breeding, Breeding::crossover);
  EXPECT_EQ(next.dancers[1].genome, before.dancers[1].genome);
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    if (s == 1) continue;
    EXPECT_EQ(next.dancers[s].parents, (std::vector<SlotRef>{{g, 1}, {g, s}}));
    // The picked parent's structure, genes from both.
    EXPECT_EQ(next.dancers[s].genome.nodes, before.dancers[1].genome.nodes);
    ASSERT_EQ(next.dancers[s].genome.connections.size(),
              before.dancers[1].genome.connections.size());
  }
}

TEST(Population, SameSeedAndPicksGiveIdenticalPopulations) {
  const Population a = grown(42, 30);
  const Population b = grown(42, 30);
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.random().state(), b.random().state());
  const Population c = grown(43, 30);
  EXPECT_FALSE(a == c);
}

TEST(Population, GoingBackBranchesAndKeepsLaterGenerations) {
  Population population = Population::random(InputKind::midi, {4, 34}, 5);
  population.mutate(0);  // generation 1
  population.mutate(1);  // generation 2
  const std::vector<Generation> before = population.generations();
  population.go_to(1);
  EXPECT_EQ(population.current_index(), 1u);
  const Generation& branch = population.mutate(1);  // generation 3, from 1
  EXPECT_EQ(branch.parent, std::optional<std::size_t>(1));
  EXPECT_EQ(population.current_index(), 3u);
  ASSERT_EQ(population.generation_count(), 4u);
  for (std::size_t g = 0; g < before.size(); ++g) EXPECT_EQ(population.generation(g), before[g]);
  // Same parent and pick as generation 2, but the generator moved on: other children.
  EXPECT_EQ(population.generation(3).dancers[1].genome, population.generation(2).dancers[1].genome);
  EXPECT_NE(population.generation(3).dancers[0].genome, population.generation(2).dancers[0].genome);
  EXPECT_THROW(population.go_to(4), std::out_of_range);
}

TEST(Population, RejectsBadPicksAndPowers) {
  Population population = Population::random(InputKind::audio, kAudio, 6);
  EXPECT_THROW(population.mutate(5), std::out_of_range);
  EXPECT_THROW(population.crossover(5), std::out_of_range);
  EXPECT_THROW(population.mutate(0, 1.5), std::invalid_argument);
  EXPECT_THROW(population.mutate(0, -0.1), std::invalid_argument);
  EXPECT_EQ(population.generation_count(), 1u);
}

// NEAT knows no body: a shape must say both counts (a dancer's comes from
// formats::dancer_shape), and one without them is refused.
TEST(Population, RefusesAShapeWithoutCounts) {
  EXPECT_THROW(Population::random(InputKind::audio, {}, 1), std::invalid_argument);
  EXPECT_THROW(Population::random(InputKind::audio, {16, 0}, 1), std::invalid_argument);
  EXPECT_NO_THROW(Population::random(InputKind::audio, {16, 1}, 1));
}

TEST(Population, InnovationNumbersMeanOneThingAcrossTheWholeTree) {
  Population population = grown(7, 40);
  population.go_to(10);
  for (int i = 0; i < 10; ++i) population.mutate(static_cast<std::size_t>(i % 5));
  std::map<Innovation, std::pair<NodeId, NodeId>> meaning;
  for (const auto& generation : population.generations()) {
    for (const auto& dancer : generation.dancers) {
      for (const auto& c : dancer.genome.connections) {
        const auto [entry, added] = meaning.try_emplace(c.innovation, c.source, c.target);
        ASSERT_EQ(entry->second, std::make_pair(c.source, c.target)) << c.innovation;
      }
    }
  }
  EXPECT_FALSE(find_population_problem(population.state()));
}

TEST(Population, RestoredStateContinuesExactly) {
  Population a = grown(8, 12);
  Population b(a.state());
  EXPECT_TRUE(a == b);
  for (int i = 0; i < 8; ++i) {
    a.mutate(static_cast<std::size_t>(i % 5), 0.3);
    b.mutate(static_cast<std::size_t>(i % 5), 0.3);
    a.crossover(2);
    b.crossover(2);
  }
  EXPECT_TRUE(a == b);
}

TEST(Population, RestoringRejectsInconsistentStates) {
  const Population a = grown(9, 3);
  PopulationState state = a.state();
  state.current = 7;
  EXPECT_THROW(Population{state}, std::invalid_argument);
  state = a.state();
  state.generations[2].parent = 2;
  EXPECT_THROW(Population{state}, std::invalid_argument);
  state = a.state();
  state.next_innovation = 10;
  EXPECT_THROW(Population{state}, std::invalid_argument);
  state = a.state();
  state.random = {};
  EXPECT_THROW(Population{state}, std::invalid_argument);
}

TEST(Population, FromFoundersRenumbersAndFillsWithMutants) {
  // Two dancers from two unrelated populations, both with hidden nodes whose
  // ids and innovations collide.
  const Genome first = grown(10, 20).dancer(0).genome;
  const Genome second = grown(11, 20).dancer(4).genome;
  ASSERT_GT(first.count(NodeKind::hidden), 0u);
  ASSERT_GT(second.count(NodeKind::hidden), 0u);
  const std::vector<Genome> founders{first, second};
  Population population = Population::from_founders(InputKind::audio, kAudio, founders, 12);
  const Generation& g = population.current();
  EXPECT_EQ(g.breeding, Breeding::founders);
  EXPECT_TRUE(g.dancers[0].parents.empty());
  EXPECT_EQ(g.dancers[2].parents, (std::vector<SlotRef>{{0, 0}}));
  EXPECT_EQ(g.dancers[3].parents, (std::vector<SlotRef>{{0, 1}}));
  EXPECT_EQ(g.dancers[4].parents, (std::vector<SlotRef>{{0, 0}}));
  // Renumbered, but the same dancers: same networks, same dance.
  InputMatrix song;
  song.names.assign(16, "pulse");
  Random random(13);
  for (int i = 0; i < 16 * 300; ++i) song.values.push_back(static_cast<float>(random.uniform()));
  EXPECT_EQ(evaluate(Network(g.dancers[0].genome), song), evaluate(Network(first), song));
  EXPECT_EQ(evaluate(Network(g.dancers[1].genome), song), evaluate(Network(second), song));
  // The two founders' hidden nodes no longer share ids.
  for (const auto& node : g.dancers[0].genome.nodes) {
    if (node.kind == NodeKind::hidden) {
      EXPECT_FALSE(g.dancers[1].genome.has_node(node.id));
    }
  }
  EXPECT_FALSE(find_population_problem(population.state()));
  population.crossover(0);
  population.mutate(1);
  EXPECT_FALSE(find_population_problem(population.state()));
}

TEST(Population, FromFoundersRejectsBadInput) {
  Random random(14);
  const Genome midi = minimal_genome({4, 34}, random, 1.0);
  const std::vector<Genome> none;
  EXPECT_THROW(Population::from_founders(InputKind::audio, kAudio, none, 1), std::invalid_argument);
  const std::vector<Genome> six(6, minimal_genome(kAudio, random, 1.0));
  EXPECT_THROW(Population::from_founders(InputKind::audio, kAudio, six, 1), std::invalid_argument);
  const std::vector<Genome> wrong{midi};
  EXPECT_THROW(Population::from_founders(InputKind::audio, kAudio, wrong, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::neat

namespace dancevo::neat {
namespace {

TEST(PopulationLoad, PutsASavedDancerIntoOneSlotAndKeepsTheOthers) {
  auto donor = Population::random(InputKind::audio, kAudio, 99);
  for (std::size_t pick : {0u, 2u, 4u}) donor.mutate(pick, 0.9);  // grown: hidden nodes, new links
  const Genome saved = donor.dancer(2).genome;

  auto population = Population::random(InputKind::audio, kAudio, 5);
  population.mutate(1);
  const Generation before = population.current();
  const std::size_t parent = population.current_index();
  const Generation& loaded = population.load(3, saved);
  EXPECT_EQ(loaded.breeding, Breeding::loaded);
  EXPECT_EQ(loaded.parent, parent);
  for (std::size_t s = 0; s < kPopulationSize; ++s) {
    if (s == 3) continue;
    EXPECT_EQ(loaded.dancers[s].genome, before.dancers[s].genome) << s;
    EXPECT_EQ(loaded.dancers[s].parents, (std::vector<SlotRef>{{parent, s}}));
  }
  // Renumbered, yet the same network: the same structure and weights.
  const Genome& in_slot = loaded.dancers[3].genome;
  EXPECT_TRUE(loaded.dancers[3].parents.empty());
  EXPECT_EQ(in_slot.nodes.size(), saved.nodes.size());
  EXPECT_EQ(in_slot.connections.size(), saved.connections.size());
  double sum_in = 0, sum_saved = 0;
  for (const auto& c : in_slot.connections) sum_in += c.weight;
  for (const auto& c : saved.connections) sum_saved += c.weight;
  EXPECT_DOUBLE_EQ(sum_in, sum_saved);
  // It breeds with the others, and the population stays valid (its file:
  // PopulationFile.ALoadedDancerReadsBack in tests/core/formats).
  population.crossover(3);
  EXPECT_FALSE(find_population_problem(population.state()).has_value());
}

TEST(PopulationLoad, RefusesOtherCountsAndBadSlots) {
  auto population = Population::random(InputKind::audio, kAudio, 5);
  const auto midi = Population::random(InputKind::midi, {4, 34}, 5);
  EXPECT_THROW(population.load(0, midi.dancer(0).genome), std::invalid_argument);
  EXPECT_THROW(population.load(5, population.dancer(0).genome), std::out_of_range);
  EXPECT_EQ(population.generation_count(), 1u);
}

}  // namespace
}  // namespace dancevo::neat
