// Reading a MIDI file and computing its four inputs, for the two shared MIDI
// songs. The "x_real_time" counter is song seconds per second of work: how many
// times faster than the song plays.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "midi/midi_features.hpp"
#include "midi/smf_reader.hpp"

namespace {

void parse_and_features(benchmark::State& state, const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(DANCEVO_SHARED_MEDIA) / (name + ".mid");
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared media not found: " + path.string()).c_str());
    return;
  }
  // From the file each time, as the add-on does when a song is chosen.
  double song_seconds = 0.0;
  for (auto _ : state) {
    const auto song = dancevo::midi::read_smf(path);
    const auto inputs = dancevo::midi::midi_features(song);
    benchmark::DoNotOptimize(inputs.values.data());
    song_seconds = song.end_seconds;
  }
  state.counters["song_s"] = song_seconds;
  state.counters["x_real_time"] = benchmark::Counter(
      song_seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(parse_and_features, ttsong_iii_imuh3, std::string("ttsong_iii_imuh3"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(parse_and_features, midnight_snow_run, std::string("midnight_snow_run"))
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
