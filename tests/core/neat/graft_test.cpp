// Grafts (neat/graft.hpp): the grafted outputs compute exactly the donor's
// values, the others exactly the host's, bit for bit, also when the parts are
// tied by recurrent links; and a graft is a generation like any other.
#include "neat/graft.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "neat/network.hpp"
#include "neat/population.hpp"
#include "neat/random.hpp"

namespace dancevo::neat {
namespace {

const GenomeShape kAudio{16, 34};

InputMatrix random_song(std::size_t steps, std::uint64_t seed) {
  InputMatrix song;
  for (std::size_t c = 0; c < kAudio.inputs; ++c) song.names.push_back("in" + std::to_string(c));
  Random random(seed);
  for (std::size_t k = 0; k < steps * kAudio.inputs; ++k)
    song.values.push_back(static_cast<float>(random.uniform()));
  return song;
}

Population grown(std::uint64_t seed, int generations) {
  Population population = Population::random(InputKind::audio, kAudio, seed);
  for (int g = 0; g < generations; ++g) population.mutate(static_cast<std::size_t>(g) % 5, 0.7);
  return population;
}

// Adds an enabled link source -> target (outputs by index) with a fresh innovation.
void tie(Genome& genome, std::size_t source, std::size_t target, double weight,
         InnovationHistory& history) {
  const NodeId s = output_node_id(kAudio, source), t = output_node_id(kAudio, target);
  if (genome.find_connection(s, t) != nullptr) return;
  genome.connections.push_back({history.fresh_innovation(), s, t, weight, true});
  sort_genes(genome);
}

// Every output of `result` over the song, checked against `donor` for the
// grafted outputs and `host` for the others.
void expect_grafted(const Genome& result, const Genome& host, const Genome& donor,
                    const std::vector<std::size_t>& outputs, const InputMatrix& song) {
  const auto got = evaluate(Network(result), song);
  const auto from_host = evaluate(Network(host), song);
  const auto from_donor = evaluate(Network(donor), song);
  std::vector<bool> grafted(kAudio.outputs, false);
  for (const std::size_t o : outputs) grafted[o] = true;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const std::size_t output = k % kAudio.outputs;
    ASSERT_EQ(got[k], grafted[output] ? from_donor[k] : from_host[k])
        << "output " << output << " step " << k / kAudio.outputs;
  }
}

const std::vector<std::vector<std::size_t>> kParts = {
    {8, 9, 10, 11},
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23},
    {0, 1, 2, 3, 4, 5, 6, 7},
    {24, 25, 26, 27, 28}};

TEST(Graft, GraftedOutputsAreTheDonorsAndTheOthersTheHosts) {
  const InputMatrix song = random_song(600, 3);
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Population population = grown(seed, 25);
    InnovationHistory history(population.state().next_node_id, population.state().next_innovation);
    for (const auto& outputs : kParts) {
      const Genome& host = population.dancer(0).genome;
      const Genome& donor = population.dancer(3).genome;
      expect_grafted(graft(host, donor, outputs, history), host, donor, outputs, song);
    }
  }
}

TEST(Graft, HoldsWhenPartsAreTiedByRecurrentLinks) {
  const InputMatrix song = random_song(600, 4);
  Population population = grown(7, 15);
  InnovationHistory history(population.state().next_node_id, population.state().next_innovation);
  Genome host = population.dancer(1).genome;
  Genome donor = population.dancer(2).genome;
  const std::vector<std::size_t> arms = kParts[1];
  // The host's torso reads its arms; the donor's arms read its legs and head,
  // and one arm reads another (ids below and above the other part's).
  tie(host, 13, 0, 0.8, history);
  tie(host, 20, 5, -0.6, history);
  tie(donor, 25, 14, 0.9, history);
  tie(donor, 9, 21, -0.7, history);
  tie(donor, 12, 22, 0.5, history);
  tie(donor, 30, 22, 0.4, history);
  for (const auto& genome : {host, donor}) ASSERT_FALSE(find_genome_problem(genome));
  const Genome result = graft(host, donor, arms, history);
  expect_grafted(result, host, donor, arms, song);
  EXPECT_GT(result.count(NodeKind::hidden), host.count(NodeKind::hidden));  // the copies
}

TEST(Graft, RefusesWrongArguments) {
  Population population = grown(8, 3);
  InnovationHistory history(population.state().next_node_id, population.state().next_innovation);
  const Genome& a = population.dancer(0).genome;
  EXPECT_THROW(graft(a, a, std::vector<std::size_t>{}, history), std::invalid_argument);
  EXPECT_THROW(graft(a, a, std::vector<std::size_t>{34}, history), std::out_of_range);
  Random random(1);
  const Genome midi = minimal_genome({4, 34}, random, 1.0);
  EXPECT_THROW(graft(a, midi, std::vector<std::size_t>{1}, history), std::invalid_argument);
}

TEST(PopulationGraft, IsAGenerationLikeAnyOther) {
  Population population = grown(9, 6);
  const std::size_t from = population.current_index();
  const Generation before = population.current();
  const auto& next = population.graft(2, std::vector<std::size_t>{14, 12, 13, 12});
  EXPECT_EQ(next.breeding, Breeding::graft);
  EXPECT_EQ(next.parent, std::optional<std::size_t>(from));
  EXPECT_EQ(next.pick, std::optional<std::size_t>(2));
  EXPECT_EQ(next.outputs, (std::vector<std::size_t>{12, 13, 14}));  // sorted, once each
  EXPECT_EQ(next.dancers[2].genome, before.dancers[2].genome);
  for (std::size_t slot : {0u, 1u, 3u, 4u})
    EXPECT_EQ(next.dancers[slot].parents, (std::vector<SlotRef>{{from, slot}, {from, 2}}));
  // Back, then a new branch, and the state still checks out.
  population.go_to(from);
  population.mutate(1, 0.5);
  EXPECT_EQ(population.generation(population.current_index()).parent,
            std::optional<std::size_t>(from));
  EXPECT_NO_THROW(Population(population.state()));
  // A graft's outputs are part of what a state must get right.
  PopulationState state = population.state();
  state.generations[from + 1].outputs.clear();
  EXPECT_THROW(Population{state}, std::invalid_argument);
  state.generations[from + 1].outputs = {13, 12};
  EXPECT_THROW(Population{state}, std::invalid_argument);
  state.generations[from + 1].outputs = {12};
  state.generations[from + 1].breeding = Breeding::crossover;  // names no outputs
  EXPECT_THROW(Population{state}, std::invalid_argument);
  EXPECT_THROW(population.graft(5, std::vector<std::size_t>{1}), std::out_of_range);
  EXPECT_THROW(population.graft(0, std::vector<std::size_t>{}), std::invalid_argument);
}

}  // namespace
}  // namespace dancevo::neat
