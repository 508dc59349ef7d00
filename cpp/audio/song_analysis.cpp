#include "audio/song_analysis.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "audio/audio_file.hpp"
#include "audio/resampler.hpp"
#include "audio/rhythm_analyzer.hpp"
#include "common/errors.hpp"

namespace dancevo::audio {

namespace {
constexpr std::size_t kBlockFrames = 16384;

// Passes samples on, with the splice's zeros inserted at its place (or at the
// end, for a splice that starts after the song).
class Splicer {
 public:
  explicit Splicer(const std::optional<SilenceSplice>& splice) {
    if (splice) {
      at_ = static_cast<std::size_t>(std::llround(splice->at_seconds * kReferenceSampleRate));
      zeros_ = static_cast<std::size_t>(std::llround(splice->seconds * kReferenceSampleRate));
    }
  }
  template <class Sink>
  void feed(std::span<const float> samples, Sink&& sink) {
    if (done_ || zeros_ == 0 || seen_ + samples.size() < at_) {
      seen_ += samples.size();
      if (!samples.empty()) sink(samples);
      return;
    }
    const std::size_t before = at_ - seen_;
    if (before > 0) sink(samples.first(before));
    finish(sink);
    seen_ += samples.size();
    if (before < samples.size()) sink(samples.subspan(before));
  }
  template <class Sink>
  void finish(Sink&& sink) {
    if (done_ || zeros_ == 0) return;
    done_ = true;
    const std::vector<float> silence(std::min<std::size_t>(zeros_, kBlockFrames), 0.0f);
    for (std::size_t left = zeros_; left > 0;) {
      const std::size_t n = std::min(left, silence.size());
      sink(std::span<const float>(silence.data(), n));
      left -= n;
    }
  }

 private:
  std::size_t at_ = 0, zeros_ = 0, seen_ = 0;
  bool done_ = false;
};
void check(const AudioAnalysisOptions& options) {
  validate(options.beats);
  if (options.silence &&
      !(std::isfinite(options.silence->at_seconds) && options.silence->at_seconds >= 0.0 &&
        std::isfinite(options.silence->seconds) && options.silence->seconds >= 0.0 &&
        options.silence->seconds <= 3600.0))
    throw std::invalid_argument("a silence splice needs a start >= 0 and 0 to 3600 seconds");
}

// Everything that hears the samples (the pulses, the rhythm), behind the splicer.
class Listener {
 public:
  Listener(const HearingParams& params, const AudioAnalysisOptions& options)
      : options_((check(options), options)),
        pulses_(params, options.keep_traces),
        splicer_(options.silence) {}

  void hear(std::span<const float> samples) {
    splicer_.feed(samples, [this](std::span<const float> part) { push(part); });
  }

  AudioAnalysis finish() {
    splicer_.finish([this](std::span<const float> part) { push(part); });
    AudioAnalysis result;
    result.pulses = pulses_.take_pulses();
    if (options_.rhythm) result.rhythm = rhythm_.finish(options_.beats);
    result.traces = pulses_.traces();
    return result;
  }

 private:
  void push(std::span<const float> part) {
    pulses_.push(part);
    if (options_.rhythm) rhythm_.push(part);
  }
  AudioAnalysisOptions options_;
  PulseAnalyzer pulses_;
  RhythmAnalyzer rhythm_;
  Splicer splicer_;
};

}  // namespace

AudioAnalysis analyze_samples(std::span<const float> samples, const HearingParams& params,
                              const AudioAnalysisOptions& options) {
  Listener listener(params, options);
  listener.hear(samples);
  AudioAnalysis result = listener.finish();
  result.source_sample_rate = kReferenceSampleRate;
  result.source_channels = 1;
  result.source_format = "samples";
  return result;
}

AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress, bool keep_traces) {
  AudioAnalysisOptions options;
  options.keep_traces = keep_traces;
  return analyze_audio_file(path, params, progress, options);
}

AudioAnalysis analyze_audio_file(const std::filesystem::path& path, const HearingParams& params,
                                 const Progress& progress, const AudioAnalysisOptions& options) {
  Listener listener(params, options);
  AudioFile file(path);
  const AudioInfo info = file.info();
  Resampler resampler(info.sample_rate, kReferenceSampleRate);
  const auto hear = [&](std::span<const float> samples) { listener.hear(samples); };

  std::vector<float> block(kBlockFrames);
  std::size_t blocks = 0;
  for (;;) {
    const std::size_t got = file.read_mono(block);
    if (got == 0) break;
    hear(resampler.process(std::span<const float>(block.data(), got)));
    if (progress && (++blocks % 16) == 0) {
      const double done = static_cast<double>(file.position()) / static_cast<double>(info.frames);
      if (!progress(std::min(done, 1.0))) throw std::runtime_error("cancelled");
    }
  }
  hear(resampler.process({}));
  if (file.position() == 0) throw InputError(path, "no audio could be decoded from the file");
  // A file that ends well before its header says is cut short. MP3 lengths are
  // estimates from the bitrate, so allow them some slack.
  const double expected = static_cast<double>(info.frames);
  if (static_cast<double>(file.position()) < 0.9 * expected)
    throw InputError(path, "the file is truncated: it declares " + std::to_string(info.frames) +
                               " frames but only " + std::to_string(file.position()) +
                               " could be decoded");
  if (progress) progress(1.0);

  AudioAnalysis result = listener.finish();
  result.source_sample_rate = info.sample_rate;
  result.source_channels = info.channels;
  result.source_format = info.format;
  return result;
}

}  // namespace dancevo::audio
