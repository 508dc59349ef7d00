// NEAT speed: connection updates per second, a whole song for five dancers,
// mutations and crossovers per second. Run with
//   build/tests/bench/neat_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "neat/crossover.hpp"
#include "neat/mutation.hpp"
#include "neat/network.hpp"
#include "neat/population.hpp"

namespace dancevo::neat {
namespace {

const GenomeShape kAudio{16, 34};
constexpr std::size_t kSongSteps = 10300;  // a 4-minute song at 1024 samples / 44.1 kHz

// A lineage mutated `mutations` times with the default parameters.
Genome grown_genome(int mutations, std::uint64_t seed) {
  Random random(seed);
  Genome genome = minimal_genome(kAudio, random, 1.0);
  InnovationHistory history(kAudio);
  for (int i = 0; i < mutations; ++i) {
    history.begin_generation();
    mutate(genome, history, random, MutationParameters{});
  }
  return genome;
}

InputMatrix random_song(std::size_t steps) {
  Random random(99);
  InputMatrix song;
  for (int c = 0; c < 16; ++c) song.names.push_back("pulse");
  song.values.resize(steps * 16);
  for (auto& v : song.values) v = static_cast<float>(random.uniform());
  return song;
}

void BM_ConnectionUpdates(benchmark::State& state) {
  const Network network(grown_genome(static_cast<int>(state.range(0)), 1));
  const InputMatrix song = random_song(kSongSteps);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(network, song));
  const double updates = static_cast<double>(network.connection_count() * song.steps());
  state.counters["connections"] = static_cast<double>(network.connection_count());
  state.counters["updates/s"] =
      benchmark::Counter(updates, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ConnectionUpdates)
    ->ArgName("mutations")
    ->Arg(0)
    ->Arg(50)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);

void BM_FiveDancersWholeSong(benchmark::State& state) {
  Random random(2);
  std::vector<Network> dancers;
  for (int i = 0; i < 5; ++i) dancers.emplace_back(minimal_genome(kAudio, random, 1.0));
  const InputMatrix song = random_song(kSongSteps);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(dancers, song));
  state.counters["updates/s"] = benchmark::Counter(5.0 * 578.0 * static_cast<double>(kSongSteps),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FiveDancersWholeSong)->Unit(benchmark::kMillisecond);

// The same into buffers allocated once: the difference to the one above is
// the cost of touching 7 MB of fresh memory (page faults).
void BM_FiveDancersWholeSongReusedBuffers(benchmark::State& state) {
  Random random(2);
  std::vector<Network> dancers;
  for (int i = 0; i < 5; ++i) dancers.emplace_back(minimal_genome(kAudio, random, 1.0));
  const InputMatrix song = random_song(kSongSteps);
  std::vector<std::vector<float>> outputs(5, std::vector<float>(kSongSteps * 34));
  for (auto _ : state) {
    for (std::size_t i = 0; i < dancers.size(); ++i) evaluate_into(dancers[i], song, outputs[i]);
    benchmark::ClobberMemory();
  }
  state.counters["updates/s"] = benchmark::Counter(5.0 * 578.0 * static_cast<double>(kSongSteps),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FiveDancersWholeSongReusedBuffers)->Unit(benchmark::kMillisecond);

// One mutation of a (copied) dancer, as the population makes each mutant.
void BM_Mutation(benchmark::State& state) {
  const Genome parent = grown_genome(static_cast<int>(state.range(0)), 3);
  Random random(4);
  InnovationHistory history(100000, 1000000);  // past every number in the parent
  for (auto _ : state) {
    history.begin_generation();
    Genome child = parent;
    mutate(child, history, random, MutationParameters{});
    benchmark::DoNotOptimize(child);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Mutation)->ArgName("grown")->Arg(0)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_Crossover(benchmark::State& state) {
  // Two relatives that differ in structure: mutants of one grown dancer.
  const Genome common = grown_genome(static_cast<int>(state.range(0)), 5);
  Random random(6);
  InnovationHistory history(100000, 1000000);
  Genome a = common;
  Genome b = common;
  for (int i = 0; i < 10; ++i) {
    mutate(a, history, random, MutationParameters{});
    mutate(b, history, random, MutationParameters{});
  }
  for (auto _ : state) benchmark::DoNotOptimize(crossover(a, b, random, CrossoverParameters{}));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Crossover)->ArgName("grown")->Arg(0)->Arg(200)->Unit(benchmark::kMicrosecond);

// A whole breeding step of the interactive population (four mutants).
void BM_PopulationMutate(benchmark::State& state) {
  Population population = Population::random(InputKind::audio, kAudio, 7);
  for (auto _ : state) {
    population.go_to(0);  // keeps the genomes minimal; the tree grows, which is cheap
    benchmark::DoNotOptimize(population.mutate(1));
  }
}
BENCHMARK(BM_PopulationMutate)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dancevo::neat

BENCHMARK_MAIN();
