#include "neat/mutation.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace dancevo::neat {
namespace {

const GenomeShape kAudio{16, 34};

MutationParameters only(double MutationParameters::*probability) {
  MutationParameters p;
  p.weight_mutation_probability = 0.0;
  p.add_node_probability = 0.0;
  p.add_connection_probability = 0.0;
  p.toggle_enable_probability = 0.0;
  p.*probability = 1.0;
  return p;
}

TEST(AddNode, SplitsAConnectionAsThePaperSays) {
  Random random(1);
  Genome g = minimal_genome(kAudio, random, 1.0);
  const Genome before = g;
  InnovationHistory history(kAudio);
  ASSERT_TRUE(add_node(g, history, random));
  ASSERT_FALSE(find_genome_problem(g));
  ASSERT_EQ(g.nodes.size(), 52u);
  ASSERT_EQ(g.connections.size(), 580u);
  EXPECT_EQ(g.nodes.back().id, 51u);
  EXPECT_EQ(g.nodes.back().kind, NodeKind::hidden);
  // Exactly one old gene was disabled; the new node sits on it.
  const ConnectionGene* split = nullptr;
  for (std::size_t i = 0; i < before.connections.size(); ++i) {
    if (g.connections[i].enabled != before.connections[i].enabled) {
      ASSERT_EQ(split, nullptr);
      split = &g.connections[i];
    }
  }
  ASSERT_NE(split, nullptr);
  EXPECT_FALSE(split->enabled);
  const ConnectionGene* in = g.find_connection(split->source, 51);
  const ConnectionGene* out = g.find_connection(51, split->target);
  ASSERT_TRUE(in && out);
  EXPECT_EQ(in->weight, 1.0);
  EXPECT_EQ(out->weight, split->weight);
  EXPECT_TRUE(in->enabled && out->enabled);
  EXPECT_EQ(in->innovation, 578u);
  EXPECT_EQ(out->innovation, 579u);
}

TEST(AddConnection, AddsANewPairWithANewInnovation) {
  Random random(2);
  Genome g = minimal_genome(kAudio, random, 1.0);
  InnovationHistory history(kAudio);
  ASSERT_TRUE(add_connection(g, history, random, MutationParameters{}));
  ASSERT_FALSE(find_genome_problem(g));  // includes: no pair twice, no link into an input
  ASSERT_EQ(g.connections.size(), 579u);
  const ConnectionGene& added = g.connections.back();
  EXPECT_EQ(added.innovation, 578u);
  // Every input/bias -> output pair already exists, so the new link must
  // start at an output (recurrent or lateral).
  EXPECT_GT(added.source, 16u);
}

TEST(AddConnection, GivesUpWhenEveryPairIsTaken) {
  // One input, one output, all three possible links present.
  Genome g;
  g.nodes = {{0, NodeKind::input}, {1, NodeKind::bias}, {2, NodeKind::output}};
  g.connections = {{0, 0, 2, 0.5, true}, {1, 1, 2, 0.5, true}, {2, 2, 2, 0.5, true}};
  InnovationHistory history(GenomeShape{1, 1});
  Random random(3);
  EXPECT_FALSE(add_connection(g, history, random, MutationParameters{}));
  EXPECT_EQ(g.connections.size(), 3u);
}

TEST(AddConnection, FeedForwardOnlyWhenRecurrenceIsOff) {
  MutationParameters p;
  p.allow_recurrent = false;
  Random random(4);
  for (int trial = 0; trial < 50; ++trial) {
    Genome g = minimal_genome({2, 3}, random, 1.0);
    InnovationHistory history(GenomeShape{2, 3});
    for (int i = 0; i < 5; ++i) {
      add_node(g, history, random);
      add_connection(g, history, random, p);
    }
    for (const auto& c : g.connections) ASSERT_NE(c.source, c.target);
  }
}

TEST(Innovation, SameChangeInOneGenerationGetsTheSameNumbers) {
  Random random(5);
  const Genome parent = minimal_genome(kAudio, random, 1.0);
  InnovationHistory history(kAudio);
  history.begin_generation();
  // The same split and the same new link made in two different children.
  const SplitInnovation first = history.split(7);
  const SplitInnovation second = history.split(7);
  EXPECT_EQ(first.node, second.node);
  EXPECT_EQ(first.incoming, second.incoming);
  EXPECT_EQ(first.outgoing, second.outgoing);
  EXPECT_EQ(history.connection(20, 30), history.connection(20, 30));
  EXPECT_NE(history.connection(20, 30), history.connection(30, 20));
  // A new generation: the same change is a new innovation.
  history.begin_generation();
  const SplitInnovation later = history.split(7);
  EXPECT_NE(later.node, first.node);
  EXPECT_NE(later.incoming, first.incoming);
}

TEST(Innovation, TwoMutantsSplittingTheSameLinkAgree) {
  // Children of one parent, mutated in the same generation, with a genome
  // whose only enabled link is the one to split.
  Genome parent;
  parent.nodes = {{0, NodeKind::input}, {1, NodeKind::bias}, {2, NodeKind::output}};
  parent.connections = {{0, 0, 2, 0.5, true}, {1, 1, 2, 0.5, false}};
  InnovationHistory history(GenomeShape{1, 1});
  history.begin_generation();
  Random random(6);
  Genome a = parent;
  Genome b = parent;
  ASSERT_TRUE(add_node(a, history, random));
  ASSERT_TRUE(add_node(b, history, random));
  EXPECT_EQ(a, b);
  EXPECT_EQ(history.next_node_id(), 4u);  // one node id handed out, not two
}

TEST(MutateWeights, PowerZeroChangesNothingAndPowerOneDoes) {
  Random random(7);
  Genome g = minimal_genome(kAudio, random, 1.0);
  const Genome before = g;
  MutationParameters p;
  p.power = 0.0;
  mutate_weights(g, random, p);
  EXPECT_EQ(g, before);
  p.power = 1.0;
  mutate_weights(g, random, p);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < g.connections.size(); ++i) {
    changed += g.connections[i].weight != before.connections[i].weight ? 1 : 0;
    ASSERT_LE(std::abs(g.connections[i].weight), p.weight_limit);
  }
  EXPECT_EQ(changed, g.connections.size());
}

TEST(MutateWeights, StrengthFollowsTheCalibratedPower) {
  // Mean absolute change of a perturbed weight is weight_step(power) * range / 2;
  // measure it at two powers (replacement off).
  auto mean_change = [](double power) {
    Random random(8);
    Genome g = minimal_genome(kAudio, random, 1.0);
    const Genome before = g;
    MutationParameters p;
    p.power = power;
    p.weight_replace_probability = 0.0;
    mutate_weights(g, random, p);
    double total = 0.0;
    for (std::size_t i = 0; i < g.connections.size(); ++i) {
      total += std::abs(g.connections[i].weight - before.connections[i].weight);
    }
    return total / static_cast<double>(g.connections.size());
  };
  // 578 draws of |U(-1,1)|: mean 1/2, standard error 0.012 (relative 2.4%).
  EXPECT_NEAR(mean_change(1.0), 0.5 * weight_step(1.0), 0.1 * 0.5 * weight_step(1.0));
  EXPECT_NEAR(mean_change(0.2), 0.5 * weight_step(0.2), 0.1 * 0.5 * weight_step(0.2));
}

TEST(WeightStep, IsTheDocumentedCurveAndGrowsWithPower) {
  EXPECT_EQ(weight_step(0.0), 0.0);
  EXPECT_NEAR(weight_step(0.1), 0.00948, 1e-12);
  EXPECT_NEAR(weight_step(0.5), 0.06, 1e-12);
  EXPECT_NEAR(weight_step(1.0), 0.30, 1e-12);
  for (int i = 1; i <= 1000; ++i)
    EXPECT_GT(weight_step(i / 1000.0), weight_step((i - 1) / 1000.0)) << i;
}

TEST(ToggleEnable, FlipsOneGene) {
  Random random(9);
  Genome g = minimal_genome(kAudio, random, 1.0);
  ASSERT_TRUE(toggle_enable(g, random));
  EXPECT_EQ(g.enabled_connection_count(), 577u);
}

TEST(Mutate, EachPartFollowsItsSwitch) {
  Random random(10);
  const Genome start = minimal_genome(kAudio, random, 1.0);
  InnovationHistory history(kAudio);
  Genome g = start;
  auto summary = mutate(g, history, random, only(&MutationParameters::add_node_probability));
  EXPECT_TRUE(summary.node_added);
  EXPECT_FALSE(summary.weights_mutated || summary.connection_added || summary.toggled);
  EXPECT_EQ(g.nodes.size(), 52u);
  g = start;
  summary = mutate(g, history, random, only(&MutationParameters::add_connection_probability));
  EXPECT_TRUE(summary.connection_added);
  EXPECT_EQ(g.nodes.size(), 51u);
  EXPECT_EQ(g.connections.size(), 579u);
}

// The paper's growth: over many mutations of one lineage, hidden nodes and
// extra connections accumulate at the rates the probabilities give.
TEST(Mutate, GrowsAsTheProbabilitiesSay) {
  const MutationParameters p;  // add node 15%, add connection 25%
  constexpr int n = 2000;      // constexpr: the lambda below reads it without a capture
  Random random(11);
  Genome g = minimal_genome({4, 34}, random, 1.0);
  InnovationHistory history(GenomeShape{4, 34});
  for (int i = 0; i < n; ++i) {
    history.begin_generation();
    mutate(g, history, random, p);
  }
  ASSERT_FALSE(find_genome_problem(g));
  const double hidden = static_cast<double>(g.count(NodeKind::hidden));
  // Each split adds one node and two connections; the rest are new links.
  const double added_links = static_cast<double>(g.connections.size()) - 170.0 - 2.0 * hidden;
  const auto within_five_sigma = [](double observed, double probability) {
    const double mean = n * probability;
    const double sigma = std::sqrt(n * probability * (1.0 - probability));
    return std::abs(observed - mean) < 5.0 * sigma;
  };
  EXPECT_TRUE(within_five_sigma(hidden, p.add_node_probability)) << hidden;
  // Tries are bounded but the network has far more free pairs than links, so
  // nearly every attempt succeeds.
  EXPECT_TRUE(within_five_sigma(added_links, p.add_connection_probability)) << added_links;
}

}  // namespace
}  // namespace dancevo::neat
