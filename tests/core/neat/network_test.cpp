#include "neat/network.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "neat/mutation.hpp"
#include "neat/sigmoid.hpp"

namespace dancevo::neat {
namespace {

// The float network against the double-precision formula: the sum is in float
// and the sigmoid's own error is below 2e-7, so 1e-6 separates rounding from
// any real mistake (a wrong delay or weight changes values by > 1e-2 here).
constexpr double kTolerance = 1e-6;

double s(double x) { return reference_sigmoid(x); }

// input 0, bias 1, outputs 2 and 3, hidden 4:
//   0 -> 4 (1.0), 4 -> 2 (2.0), 2 -> 2 (-0.5, a self-loop),
//   1 -> 3 (0.3), 3 -> 4 (0.7, recurrent), 0 -> 2 (5.0, disabled)
Genome hand_built() {
  Genome g;
  g.nodes = {{0, NodeKind::input},
             {1, NodeKind::bias},
             {2, NodeKind::output},
             {3, NodeKind::output},
             {4, NodeKind::hidden}};
  g.connections = {{0, 0, 4, 1.0, true}, {1, 4, 2, 2.0, true}, {2, 2, 2, -0.5, true},
                   {3, 1, 3, 0.3, true}, {4, 3, 4, 0.7, true}, {5, 0, 2, 5.0, false}};
  return g;
}

TEST(Network, HandBuiltRecurrentNetworkStepByStep) {
  Network network(hand_built());
  EXPECT_EQ(network.connection_count(), 5u);
  EXPECT_EQ(network.node_count(), 5u);
  const std::vector<double> x{1.0, 0.0, 0.5, 0.25, 0.0};
  double h = 0.0, o0 = 0.0, o1 = 0.0;  // after reset
  for (std::size_t t = 0; t < x.size(); ++t) {
    // Every node from the previous step's activations; inputs from this step.
    const double h_next = s(1.0 * x[t] + 0.7 * o1);
    const double o0_next = s(2.0 * h - 0.5 * o0);
    const double o1_next = s(0.3 * 1.0);
    h = h_next;
    o0 = o0_next;
    o1 = o1_next;
    const float input = static_cast<float>(x[t]);
    network.step(std::span<const float>(&input, 1));
    ASSERT_EQ(network.outputs().size(), 2u);
    EXPECT_NEAR(network.outputs()[0], o0, kTolerance) << "step " << t;
    EXPECT_NEAR(network.outputs()[1], o1, kTolerance) << "step " << t;
    EXPECT_NEAR(network.activations()[4], h, kTolerance) << "step " << t;
    EXPECT_EQ(network.activations()[0], input);
    EXPECT_EQ(network.activations()[1], 1.0f);
  }
}

TEST(Network, SignalTravelsOneLinkPerStep) {
  Network network(hand_built());
  const float one = 1.0f;
  const float zero = 0.0f;
  // Step 0: the input reaches the hidden node, but output 0 still reads the
  // hidden node's old value 0 and its own 0: sigmoid(0) = 0.5 exactly.
  network.step(std::span<const float>(&one, 1));
  EXPECT_EQ(network.outputs()[0], 0.5f);
  const float hidden0 = network.activations()[4];
  EXPECT_NEAR(hidden0, s(1.0), kTolerance);
  // Step 1: now output 0 sees that hidden value (and its own 0.5).
  network.step(std::span<const float>(&zero, 1));
  EXPECT_NEAR(network.outputs()[0], s(2.0 * s(1.0) - 0.5 * 0.5), kTolerance);
}

TEST(Network, InputWiredToAnOutputShowsInTheSameStep) {
  Genome g;
  g.nodes = {{0, NodeKind::input}, {1, NodeKind::bias}, {2, NodeKind::output}};
  g.connections = {{0, 0, 2, 0.8, true}};
  Network network(g);
  const float x = 0.6f;
  network.step(std::span<const float>(&x, 1));
  EXPECT_NEAR(network.outputs()[0], s(0.8 * 0.6), kTolerance);
}

TEST(Network, SelfLoopAloneConvergesToItsFixedPoint) {
  // o = s(w o + b): iterate the formula in double alongside the network.
  Genome g;
  g.nodes = {{0, NodeKind::input}, {1, NodeKind::bias}, {2, NodeKind::output}};
  g.connections = {{0, 2, 2, -1.3, true}, {1, 1, 2, 0.4, true}};
  Network network(g);
  double o = 0.0;
  const float x = 0.0f;
  for (int t = 0; t < 40; ++t) {
    o = s(-1.3 * o + 0.4);
    network.step(std::span<const float>(&x, 1));
    ASSERT_NEAR(network.outputs()[0], o, 4 * kTolerance) << t;
  }
}

TEST(Network, StatePersistsUntilReset) {
  Network network(hand_built());
  const float one = 1.0f;
  network.step(std::span<const float>(&one, 1));
  network.step(std::span<const float>(&one, 1));
  const std::vector<float> after_two(network.outputs().begin(), network.outputs().end());
  network.reset();
  EXPECT_EQ(network.activations()[4], 0.0f);
  network.step(std::span<const float>(&one, 1));
  EXPECT_NE(network.outputs()[0], after_two[0]);
  network.step(std::span<const float>(&one, 1));
  EXPECT_EQ(std::vector<float>(network.outputs().begin(), network.outputs().end()), after_two);
}

TEST(Network, RejectsWrongInputCountAndBadGenomes) {
  Network network(hand_built());
  const float two[2] = {0.0f, 0.0f};
  EXPECT_THROW(network.step(std::span<const float>(two, 2)), std::invalid_argument);
  Genome bad = hand_built();
  bad.connections[0].target = 9;
  EXPECT_THROW(Network{bad}, std::invalid_argument);
}

InputMatrix random_song(std::size_t steps, std::size_t channels, Random& random) {
  InputMatrix m;
  for (std::size_t c = 0; c < channels; ++c) m.names.push_back("pulse " + std::to_string(c));
  m.values.resize(steps * channels);
  for (auto& v : m.values) v = static_cast<float>(random.uniform());
  return m;
}

TEST(Evaluate, EqualsSteppingAndStartsFromReset) {
  Random random(1);
  Genome g = minimal_genome({16, 34}, random, 1.0);
  InnovationHistory history(GenomeShape{16, 34});
  for (int i = 0; i < 60; ++i) mutate(g, history, random, MutationParameters{});
  ASSERT_GT(g.count(NodeKind::hidden), 3u);
  Network network(g);
  const InputMatrix song = random_song(200, 16, random);
  network.step(song.row(5));  // evaluate() must ignore this state
  const std::vector<float> all = evaluate(network, song);
  ASSERT_EQ(all.size(), 200u * 34u);
  network.reset();
  for (std::size_t t = 0; t < song.steps(); ++t) {
    network.step(song.row(t));
    for (std::size_t k = 0; k < 34; ++k) {
      ASSERT_EQ(all[t * 34 + k], network.outputs()[k]) << t << " " << k;
      ASSERT_GE(all[t * 34 + k], 0.0f);
      ASSERT_LE(all[t * 34 + k], 1.0f);
    }
  }
}

TEST(Evaluate, BatchGivesEachNetworksOwnResult) {
  Random random(2);
  std::vector<Network> networks;
  for (int i = 0; i < 5; ++i) networks.emplace_back(minimal_genome({4, 34}, random, 1.0));
  const InputMatrix song = random_song(50, 4, random);
  const auto results = evaluate(networks, song);
  ASSERT_EQ(results.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(results[i], evaluate(networks[i], song));
  EXPECT_NE(results[0], results[1]);
  EXPECT_THROW(evaluate(networks[0], random_song(10, 16, random)), std::invalid_argument);
  std::vector<float> buffer(50 * 34, -1.0f);
  evaluate_into(networks[3], song, buffer);
  EXPECT_EQ(buffer, results[3]);
  std::vector<float> short_buffer(49 * 34);
  EXPECT_THROW(evaluate_into(networks[3], song, short_buffer), std::invalid_argument);
}

TEST(Sigmoid, PortableVersionIsWithin2e7OfTheExactOne) {
  double worst = 0.0;
  for (int i = -300000; i <= 300000; ++i) {
    const float x = static_cast<float>(i) * 1e-4f;  // [-30, 30]
    worst = std::max(worst, std::abs(steepened_sigmoid(x) - reference_sigmoid(x)));
  }
  EXPECT_LT(worst, 2e-7);
  EXPECT_EQ(steepened_sigmoid(0.0f), 0.5f);
  EXPECT_EQ(steepened_sigmoid(1000.0f), 1.0f);
  EXPECT_LT(steepened_sigmoid(-1000.0f), 1e-30f);
  EXPECT_GE(steepened_sigmoid(-1000.0f), 0.0f);
}

}  // namespace
}  // namespace dancevo::neat
