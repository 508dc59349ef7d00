// File speed: a population file as the add-on writes it after every breeding
// click, written and read. Run with
//   build/tests/bench/formats_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "formats/population_file.hpp"

namespace dancevo::formats {
namespace {

const neat::GenomeShape kAudio{16, 34};

// The population file the add-on writes after every breeding click: 21
// generations of audio dancers (20 breeding steps, every fifth a crossover),
// so the genomes have grown a little past the 578 starting links.
PopulationFile grown_audio_population_file() {
  neat::Population population = neat::Population::random(InputKind::audio, kAudio, 8);
  for (std::size_t step = 0; step < 20; ++step) {
    if (step % 5 == 4) {
      population.crossover(step % neat::kPopulationSize);
    } else {
      population.mutate((step * 3) % neat::kPopulationSize);
    }
  }
  return PopulationFile{population, std::string(motion::kDefaultChannelMapName),
                        nlohmann::json{{"preset", "musical"}},
                        nlohmann::json{{"path", "/songs/a.mp3"}}};
}

void report_size(benchmark::State& state, const std::string& text, const PopulationFile& file) {
  const auto generations = static_cast<double>(file.population.generation_count());
  state.counters["KB"] = static_cast<double>(text.size()) / 1000.0;
  state.counters["KB/generation"] = static_cast<double>(text.size()) / 1000.0 / generations;
}

void BM_PopulationFileFormat(benchmark::State& state) {
  const PopulationFile file = grown_audio_population_file();
  std::string text;
  for (auto _ : state) {
    text = format_population(file);
    benchmark::DoNotOptimize(text.data());
  }
  report_size(state, text, file);
}
BENCHMARK(BM_PopulationFileFormat)->Unit(benchmark::kMillisecond);

void BM_PopulationFileParse(benchmark::State& state) {
  const PopulationFile file = grown_audio_population_file();
  const std::string text = format_population(file);
  for (auto _ : state) benchmark::DoNotOptimize(parse_population(text));
  report_size(state, text, file);
}
BENCHMARK(BM_PopulationFileParse)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dancevo::formats

BENCHMARK_MAIN();
