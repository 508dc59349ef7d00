// How fast network outputs become joint angles: five dancers over a 4-minute song.
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include "common/input_matrix.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/perform.hpp"

namespace {

using namespace dancevo;
using namespace dancevo::motion;

constexpr std::size_t kDancers = 5;
// 4 minutes of reference steps (10,336), as the audio front end would cut them.
const std::size_t kSongSteps = static_cast<std::size_t>(std::ceil(240.0 / kStepSeconds));

std::vector<std::vector<float>> random_dancers() {
  std::mt19937 generator(2010);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<std::vector<float>> dancers(kDancers, std::vector<float>(kSongSteps * kChannelCount));
  for (auto& outputs : dancers) {
    for (float& output : outputs) output = uniform(generator);
  }
  return dancers;
}

void BM_PerformFiveDancersFourMinutes(benchmark::State& state) {
  const double fps = static_cast<double>(state.range(0));
  const auto dancers = random_dancers();
  const std::vector<std::span<const float>> views(dancers.begin(), dancers.end());
  const ChannelMap& map = humanoid_34();
  std::size_t frames = 0;
  for (auto _ : state) {
    auto performances = perform_all(views, kSongSteps, kStepSeconds, fps, map);
    frames = performances.front().frames;
    benchmark::DoNotOptimize(performances.data());
    benchmark::ClobberMemory();
  }
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["angles_per_second"] =
      benchmark::Counter(static_cast<double>(kDancers * frames * kChannelCount) *
                             static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PerformFiveDancersFourMinutes)
    ->Arg(30)
    ->Arg(60)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();  // the work is spread over threads

// The same into memory allocated once (as the Python module can do with a
// numpy array): the motor model alone, without the first-touch cost of fresh
// pages, which dominates perform_all on some virtual machines.
void BM_PerformAllIntoFiveDancersFourMinutes(benchmark::State& state) {
  const double fps = static_cast<double>(state.range(0));
  const auto dancers = random_dancers();
  const std::vector<std::span<const float>> views(dancers.begin(), dancers.end());
  const ChannelMap& map = humanoid_34();
  const std::size_t frames = frame_count(kSongSteps, kStepSeconds, fps);
  std::vector<double> angles(kDancers * frames * kChannelCount);
  for (auto _ : state) {
    perform_all_into(views, kSongSteps, kStepSeconds, fps, map, angles);
    benchmark::ClobberMemory();
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_PerformAllIntoFiveDancersFourMinutes)
    ->Arg(30)
    ->Arg(60)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// One dancer on one thread, into memory allocated once.
void BM_PerformIntoOneDancerFourMinutes(benchmark::State& state) {
  const auto dancers = random_dancers();
  const ChannelMap& map = humanoid_34();
  const std::size_t frames = frame_count(kSongSteps, kStepSeconds, 30.0);
  std::vector<double> angles(frames * kChannelCount);
  for (auto _ : state) {
    perform_into(dancers[0], kSongSteps, kStepSeconds, 30.0, map, angles);
    benchmark::ClobberMemory();
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_PerformIntoOneDancerFourMinutes)->Unit(benchmark::kMicrosecond);

void BM_ParseHumanoid34(benchmark::State& state) {
  for (auto _ : state) {
    auto map = parse_channel_map(humanoid_34_json(), "<built-in>");
    benchmark::DoNotOptimize(map.channels.data());
  }
}
BENCHMARK(BM_ParseHumanoid34)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
