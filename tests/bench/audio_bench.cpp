// Hearing speed, as a multiple of real time: the analysis alone (samples
// already in memory), decoding plus analysis of a whole file, and Debian's
// aubioonset on the same file in the same run. The song comes from
// DANCEVO_BENCH_SONG (tools/bench.sh makes a 4-minute MP3 and FLAC).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "audio/audio_file.hpp"
#include "audio/resampler.hpp"
#include "audio/song_analysis.hpp"
#include "cli/subprocess.hpp"

namespace {

using namespace dancevo;

std::filesystem::path bench_song(const char* variable) {
  const char* path = std::getenv(variable);
  return path != nullptr ? std::filesystem::path(path) : std::filesystem::path();
}

// The whole song, decoded and resampled once, for the analysis-only case.
const std::vector<float>& decoded_song() {
  static const std::vector<float> samples = [] {
    std::vector<float> all;
    audio::AudioFile file(bench_song("DANCEVO_BENCH_SONG"));
    audio::Resampler resampler(file.info().sample_rate, kReferenceSampleRate);
    std::vector<float> block(16384);
    while (const std::size_t got = file.read_mono(block)) {
      const auto out = resampler.process(std::span<const float>(block.data(), got));
      all.insert(all.end(), out.begin(), out.end());
    }
    return all;
  }();
  return samples;
}

void report_realtime(benchmark::State& state, double song_seconds) {
  // Seconds of song per second of work: the multiple of real time.
  state.counters["x_realtime"] =
      benchmark::Counter(song_seconds, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_AnalysisOnly(benchmark::State& state, const audio::HearingParams& params) {
  const auto& samples = decoded_song();
  for (auto _ : state) {
    audio::PulseAnalyzer analyzer(params);
    analyzer.push(samples);
    benchmark::DoNotOptimize(analyzer.pulses().values.data());
  }
  report_realtime(state, static_cast<double>(samples.size()) / kReferenceSampleRate);
}

void BM_DecodeAndAnalyse(benchmark::State& state, const char* variable) {
  const auto path = bench_song(variable);
  double seconds = 0;
  for (auto _ : state) {
    const auto result = audio::analyze_audio_file(path, audio::musical_preset());
    seconds = result.pulses.seconds();
    benchmark::DoNotOptimize(result.pulses.values.data());
  }
  report_realtime(state, seconds);
}

void BM_AubioOnset(benchmark::State& state) {
  const auto path = bench_song("DANCEVO_BENCH_SONG");
  if (!cli::on_path("aubioonset")) {
    state.SkipWithError("aubioonset is not installed (apt-get install aubio-tools)");
    return;
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(cli::run_and_capture({"aubioonset", "-i", path.string()}));
  report_realtime(state, static_cast<double>(decoded_song().size()) / kReferenceSampleRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_AnalysisOnly, paper, audio::paper_preset())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AnalysisOnly, musical, audio::musical_preset())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DecodeAndAnalyse, mp3, "DANCEVO_BENCH_SONG")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DecodeAndAnalyse, flac, "DANCEVO_BENCH_FLAC")->Unit(benchmark::kMillisecond);
// aubioonset runs in a child process: only wall-clock time sees its work.
BENCHMARK(BM_AubioOnset)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
