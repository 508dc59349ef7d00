#pragma once
// Converts a mono stream from a song's own rate to the paper's 44.1 kHz, so
// that every song is heard through the same 1024-sample window of about 1/43 s
// and the same band edges in Hz. libsoxr does the work: it is fast, streaming,
// and compensates its own filter delay, so pulses stay where the beats are.
#include <memory>
#include <span>
#include <vector>

namespace dancevo::audio {

class Resampler {
 public:
  Resampler(double input_rate, double output_rate);
  ~Resampler();
  Resampler(Resampler&&) noexcept;
  Resampler& operator=(Resampler&&) noexcept;
  Resampler(const Resampler&) = delete;
  Resampler& operator=(const Resampler&) = delete;

  // Feeds `input` and returns the output samples ready so far (a view into an
  // internal buffer, valid until the next call). An empty input flushes the
  // filter's tail: call it once at the end of the song.
  std::span<const float> process(std::span<const float> input);

  bool passthrough() const noexcept { return !soxr_; }

 private:
  struct Soxr;
  std::unique_ptr<Soxr> soxr_;  // empty when the rates are equal
  double ratio_;
  std::vector<float> output_;
};

}  // namespace dancevo::audio
