#include "neat/genome.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "neat/random.hpp"

namespace dancevo::neat {
namespace {

TEST(Genome, NewAudioDancerHas51NodesAnd578Connections) {
  Random random(1);
  const Genome g = minimal_genome({16, 34}, random, 1.0);
  EXPECT_EQ(g.nodes.size(), 51u);
  EXPECT_EQ(g.connections.size(), 578u);
  EXPECT_EQ(g.enabled_connection_count(), 578u);
  EXPECT_EQ(g.count(NodeKind::input), 16u);
  EXPECT_EQ(g.count(NodeKind::bias), 1u);
  EXPECT_EQ(g.count(NodeKind::output), 34u);
  EXPECT_EQ(g.count(NodeKind::hidden), 0u);
  EXPECT_FALSE(find_genome_problem(g));
}

TEST(Genome, NewMidiDancerHas170Connections) {
  Random random(1);
  const Genome g = minimal_genome({4, 34}, random, 1.0);
  EXPECT_EQ(g.nodes.size(), 39u);
  EXPECT_EQ(g.connections.size(), 170u);
  EXPECT_EQ(g.shape(), (GenomeShape{4, 34}));
}

TEST(Genome, FixedLayoutAndNumbering) {
  Random random(2);
  const GenomeShape shape{16, 34};
  const Genome g = minimal_genome(shape, random, 0.5);
  EXPECT_EQ(g.nodes[16].kind, NodeKind::bias);
  EXPECT_EQ(g.nodes[16].id, 16u);
  EXPECT_EQ(g.nodes[17].kind, NodeKind::output);
  EXPECT_EQ(first_hidden_node_id(shape), 51u);
  EXPECT_EQ(first_free_innovation(shape), 578u);
  // bias (source index 16) -> output 3 (node 20) has innovation 16 * 34 + 3.
  const ConnectionGene* c = g.find_connection(16, 20);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->innovation, 16u * 34u + 3u);
  for (const auto& gene : g.connections) {
    EXPECT_GE(gene.weight, -0.5);
    EXPECT_LT(gene.weight, 0.5);
  }
}

class GenomeProblem : public ::testing::Test {
 protected:
  GenomeProblem() {
    Random random(3);
    genome = minimal_genome({4, 34}, random, 1.0);
  }
  std::string problem() const { return find_genome_problem(genome).value_or("(none)"); }
  Genome genome;
};

TEST_F(GenomeProblem, DuplicateNodeId) {
  genome.nodes.insert(genome.nodes.begin() + 2, genome.nodes[2]);
  EXPECT_NE(problem().find("duplicate node id 2"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, DuplicateInnovation) {
  genome.connections[1].innovation = genome.connections[0].innovation;
  EXPECT_NE(problem().find("duplicate innovation 0"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, UnknownNode) {
  genome.connections[5].source = 99;
  EXPECT_NE(problem().find("unknown node id 99"), std::string::npos) << problem();
  EXPECT_NE(problem().find("dangling"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, ConnectionIntoAnInput) {
  genome.connections[5].target = 1;
  EXPECT_NE(problem().find("input or bias node 1"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, InfiniteAndNaNWeights) {
  genome.connections[5].weight = std::numeric_limits<double>::infinity();
  EXPECT_NE(problem().find("not finite"), std::string::npos) << problem();
  genome.connections[5].weight = std::nan("");
  EXPECT_NE(problem().find("not finite"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, TwoConnectionsBetweenOnePair) {
  auto copy = genome.connections[0];
  copy.innovation = 1000;
  genome.connections.push_back(copy);
  EXPECT_NE(problem().find("two connections"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, NodesOutOfLayout) {
  genome.nodes[2].kind = NodeKind::output;  // an output among the inputs
  EXPECT_NE(problem().find("id layout"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, NoBias) {
  genome.nodes.erase(genome.nodes.begin() + 4);
  EXPECT_NE(problem().find("bias"), std::string::npos) << problem();
}

TEST_F(GenomeProblem, SoundGenomeHasNone) { EXPECT_EQ(problem(), "(none)"); }

}  // namespace
}  // namespace dancevo::neat
