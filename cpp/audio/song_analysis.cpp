#include "audio/song_analysis.hpp"

#include <stdexcept>
#include <vector>

#include "audio/audio_file.hpp"
#include "audio/resampler.hpp"
#include "common/errors.hpp"

namespace dancevo::audio {

namespace {
constexpr std::size_t kBlockFrames = 16384;
}

AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress, bool keep_traces) {
  AudioFile file(path);
  const AudioInfo info = file.info();
  Resampler resampler(info.sample_rate, kReferenceSampleRate);
  PulseAnalyzer analyzer(params, keep_traces);

  std::vector<float> block(kBlockFrames);
  std::size_t blocks = 0;
  for (;;) {
    const std::size_t got = file.read_mono(block);
    if (got == 0) break;
    analyzer.push(resampler.process(std::span<const float>(block.data(), got)));
    if (progress && (++blocks % 16) == 0) {
      const double done = static_cast<double>(file.position()) / static_cast<double>(info.frames);
      if (!progress(std::min(done, 1.0))) throw std::runtime_error("cancelled");
    }
  }
  analyzer.push(resampler.process({}));
  if (file.position() == 0) throw InputError(path, "no audio could be decoded from the file");
  // A file that ends well before its header says is cut short. MP3 lengths are
  // estimates from the bitrate, so allow them some slack.
  const double expected = static_cast<double>(info.frames);
  if (static_cast<double>(file.position()) < 0.9 * expected)
    throw InputError(path, "the file is truncated: it declares " + std::to_string(info.frames) +
                               " frames but only " + std::to_string(file.position()) +
                               " could be decoded");
  if (progress) progress(1.0);

  AudioAnalysis result;
  result.pulses = analyzer.take_pulses();
  result.traces = analyzer.traces();
  result.source_sample_rate = info.sample_rate;
  result.source_channels = info.channels;
  result.source_format = info.format;
  return result;
}

}  // namespace dancevo::audio
