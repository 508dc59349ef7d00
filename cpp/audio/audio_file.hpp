#pragma once
// Reading a song from disk, block by block, as mono samples at its own rate.
// libsndfile decodes every format we accept (WAV, FLAC, OGG/Vorbis, MP3 and
// more) behind one streaming interface, so an hour-long song never has to sit
// in memory whole.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace dancevo::audio {

struct AudioInfo {
  double sample_rate = 0;
  int channels = 0;
  std::int64_t frames = 0;  // as the file declares it; the decoder checks it
  std::string format;       // e.g. "MP3", "FLAC", "WAV (Microsoft)"
  double seconds() const { return sample_rate > 0 ? static_cast<double>(frames) / sample_rate : 0; }
};

// The sample rates we accept: the paper's 1024-sample window needs enough
// bandwidth to hold its bands, and anything beyond studio rates is a broken header.
inline constexpr double kMinSampleRate = 8000;
inline constexpr double kMaxSampleRate = 192000;

class AudioFile {
 public:
  // Opens and checks the header. Throws InputError naming the file and the
  // problem: missing, empty, not audio, unsupported rate, no channels...
  explicit AudioFile(const std::filesystem::path& path);
  ~AudioFile();
  AudioFile(AudioFile&&) noexcept;
  AudioFile& operator=(AudioFile&&) noexcept;
  AudioFile(const AudioFile&) = delete;
  AudioFile& operator=(const AudioFile&) = delete;

  const AudioInfo& info() const noexcept { return info_; }
  const std::filesystem::path& path() const noexcept { return path_; }

  // Reads up to `mono.size()` frames, mixed to mono (the mean of the channels),
  // into `mono`; returns how many were read, 0 at the end. Throws InputError on
  // a decoding error or a sample that is not a finite number.
  std::size_t read_mono(std::span<float> mono);

  // Frames read so far.
  std::int64_t position() const noexcept { return position_; }

 private:
  struct Handle;
  std::filesystem::path path_;
  AudioInfo info_;
  std::unique_ptr<Handle> handle_;
  std::vector<float> interleaved_;
  std::int64_t position_ = 0;
};

}  // namespace dancevo::audio
