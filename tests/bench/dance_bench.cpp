// The core's share of a breeding click: five dancers heard over a 4-minute
// song (10,336 steps) and turned into 30 fps joint angles, buffers reused as
// the add-on reuses them between clicks; with the `paper` model and with the
// `musical` one (its drive computed from the song's rhythm in every click, as
// the add-on does). And the choice of the variants a mutate click shows (24
// candidates dancing the song's eight 3-second clips), beside a plain mutate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "breeding/variants.hpp"
#include "dance/choreographer.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "motion/motion_model.hpp"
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

// 120 bpm over the song, the level rising and falling by 20 dB every 30 s.
Rhythm four_minute_rhythm(std::size_t steps) {
  Rhythm rhythm;
  rhythm.beat_source = BeatSource::tracked;
  const double seconds = static_cast<double>(steps) * rhythm.step_seconds;
  for (double t = 0.25; t < seconds; t += 0.5) rhythm.beats.push_back(t);
  rhythm.level_db.resize(steps);
  for (std::size_t k = 0; k < steps; ++k)
    rhythm.level_db[k] = static_cast<float>(
        -20.0 + 10.0 * std::sin(static_cast<double>(k) * rhythm.step_seconds * 0.2));
  return rhythm;
}

std::vector<neat::Genome> five_dancers(int mutations) {
  auto population = neat::Population::random(InputKind::audio, {16, motion::kChannelCount}, 1);
  for (int i = 0; i < mutations; ++i) population.mutate(static_cast<std::size_t>(i % 5), 0.7);
  std::vector<neat::Genome> five;
  for (const auto& dancer : population.current().dancers) five.push_back(dancer.genome);
  return five;
}

void BM_FiveDancersHeardAndPerformed(benchmark::State& state) {
  const InputMatrix song = four_minute_song();
  const auto five = five_dancers(static_cast<int>(state.range(0)));
  dance::Choreographer choreographer(motion::humanoid_34());
  std::vector<double> degrees(5 * choreographer.frames(song, 30) * 34);
  for (auto _ : state) {
    choreographer.perform_into(five, song, 30, degrees);
    benchmark::DoNotOptimize(degrees.data());
  }
}

void BM_FiveMusicalDancersHeardAndPerformed(benchmark::State& state) {
  const InputMatrix song = four_minute_song();
  const Rhythm rhythm = four_minute_rhythm(song.values.size() / 16);
  const auto five = five_dancers(static_cast<int>(state.range(0)));
  const motion::Motion motion = motion::default_motion();
  dance::Choreographer choreographer(motion::humanoid_34());
  std::vector<double> degrees(5 * choreographer.frames(song, 30) * 34);
  for (auto _ : state) {
    choreographer.perform_into(five, song, rhythm, motion, 30, degrees);
    benchmark::DoNotOptimize(degrees.data());
  }
}

// One mutate click's breeding (the dancing of the new generation is the
// benchmark above): 0 plain, 1 the four most different of 24 on the song.
void BM_MutateClick(benchmark::State& state) {
  const InputMatrix song = four_minute_song();
  const Rhythm rhythm = four_minute_rhythm(song.values.size() / 16);
  const motion::Motion motion = motion::default_motion();
  auto population = neat::Population::random(InputKind::audio, {16, motion::kChannelCount}, 1);
  for (int i = 0; i < 20; ++i) population.mutate(static_cast<std::size_t>(i % 5), 0.5);
  const std::size_t from = population.current_index();
  const bool choose = state.range(0) == 1;
  for (auto _ : state) {
    population.go_to(from);
    if (choose) {
      const auto clips =
          breeding::choice_clips(song, rhythm);  // cut in every click, as the add-on does
      benchmark::DoNotOptimize(
          &breeding::mutate_worth_looking(population, 0, 0.5, {}, clips, motion));
    } else {
      benchmark::DoNotOptimize(&population.mutate(0, 0.5));
    }
  }
}

}  // namespace

BENCHMARK(BM_MutateClick)
    ->ArgName("choose")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_FiveMusicalDancersHeardAndPerformed)
    ->Arg(0)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_FiveDancersHeardAndPerformed)
    ->Arg(0)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
