// The core's share of a breeding click: five dancers heard over a 4-minute
// song (10,336 steps) and turned into 30 fps joint angles, buffers reused as
// the add-on reuses them between clicks.
#include <benchmark/benchmark.h>

#include <vector>

#include "dance/choreographer.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "neat/population.hpp"

namespace {

using namespace dancevo;

InputMatrix four_minute_song() {
  InputMatrix song;
  song.names.assign(16, "x");
  const std::size_t steps = 10336;
  song.values.resize(steps * 16);
  for (std::size_t i = 0; i < song.values.size(); ++i)
    song.values[i] = static_cast<float>((i * 2654435761u) % 1000) / 1000.0f;  // busy, varied inputs
  return song;
}

void BM_FiveDancersHeardAndPerformed(benchmark::State& state) {
  const InputMatrix song = four_minute_song();
  auto population = neat::Population::random(InputKind::audio, {16, motion::kChannelCount}, 1);
  for (int i = 0; i < state.range(0); ++i) population.mutate(static_cast<std::size_t>(i % 5), 0.7);
  std::vector<neat::Genome> five;
  for (const auto& dancer : population.current().dancers) five.push_back(dancer.genome);
  dance::Choreographer choreographer(motion::humanoid_34());
  std::vector<double> degrees(5 * choreographer.frames(song, 30) * 34);
  for (auto _ : state) {
    choreographer.perform_into(five, song, 30, degrees);
    benchmark::DoNotOptimize(degrees.data());
  }
}

}  // namespace

BENCHMARK(BM_FiveDancersHeardAndPerformed)
    ->Arg(0)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
