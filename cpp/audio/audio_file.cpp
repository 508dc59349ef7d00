#include "audio/audio_file.hpp"

#include <sndfile.h>

#include <cmath>
#include <fstream>
#include <string>
#include <system_error>

#include "common/errors.hpp"

namespace dancevo::audio {

struct AudioFile::Handle {
  SNDFILE* file = nullptr;
  ~Handle() {
    if (file != nullptr) sf_close(file);
  }
};

namespace {

std::string format_name(int format) {
  SF_FORMAT_INFO info{};
  info.format = format & SF_FORMAT_TYPEMASK;
  if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof(info)) == 0 && info.name != nullptr)
    return info.name;
  return "unknown";
}

// libsndfile's own messages are short and technical, and for a file it cannot
// recognise it claims the file does not exist: say what it means for a song.
std::string open_problem() {
  std::string problem =
      "is not a WAV, FLAC, OGG/Vorbis or MP3 file that can be read, or it is damaged";
  const std::string detail = sf_strerror(nullptr);
  if (detail.find("SF_INFO struct incomplete") != std::string::npos) {
    // libsndfile's words for a 0 Hz header, which mean nothing to a user.
    problem += " (its header declares a sample rate of 0 Hz or is incomplete)";
  } else if (detail.find("does not exist") == std::string::npos) {
    problem += " (" + detail + ")";
  }
  return problem;
}

void check_readable(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw InputError(path, "no such file");
  if (std::filesystem::is_directory(status)) throw InputError(path, "is a folder, not a song");
  if (std::filesystem::file_size(path, error) == 0 && !error)
    throw InputError(path, "the file is empty");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError(path, "cannot be opened for reading (permissions?)");
}

}  // namespace

AudioFile::AudioFile(const std::filesystem::path& path)
    : path_(path), handle_(std::make_unique<Handle>()) {
  check_readable(path);
  SF_INFO sf_info{};
  handle_->file = sf_open(path.c_str(), SFM_READ, &sf_info);
  if (handle_->file == nullptr) throw InputError(path, open_problem());

  info_.sample_rate = sf_info.samplerate;
  info_.channels = sf_info.channels;
  info_.frames = sf_info.frames;
  info_.format = format_name(sf_info.format);
  if (info_.channels <= 0) throw InputError(path, "the file declares no audio channels");
  if (info_.sample_rate < kMinSampleRate || info_.sample_rate > kMaxSampleRate)
    throw InputError(path, "sample rate " + std::to_string(sf_info.samplerate) +
                               " Hz is not supported (8 to 192 kHz)");
  if (info_.frames <= 0) throw InputError(path, "the file holds no audio samples");
  // Integer formats come out in [-1, 1]; float files keep their own scale.
  sf_command(handle_->file, SFC_SET_NORM_FLOAT, nullptr, SF_TRUE);
}

AudioFile::~AudioFile() = default;
AudioFile::AudioFile(AudioFile&&) noexcept = default;
AudioFile& AudioFile::operator=(AudioFile&&) noexcept = default;

std::size_t AudioFile::read_mono(std::span<float> mono) {
  const auto channels = static_cast<std::size_t>(info_.channels);
  interleaved_.resize(mono.size() * channels);
  const sf_count_t got =
      sf_readf_float(handle_->file, interleaved_.data(), static_cast<sf_count_t>(mono.size()));
  if (got < 0 || sf_error(handle_->file) != SF_ERR_NO_ERROR)
    throw InputError(path_, std::string("decoding failed: ") + sf_strerror(handle_->file));
  const auto frames = static_cast<std::size_t>(got);
  const float scale = 1.0f / static_cast<float>(channels);
  for (std::size_t frame = 0; frame < frames; ++frame) {
    const float* samples = interleaved_.data() + frame * channels;
    float sum = 0;
    for (std::size_t c = 0; c < channels; ++c) sum += samples[c];
    if (!std::isfinite(sum)) {
      const auto at = static_cast<double>(position_ + static_cast<std::int64_t>(frame));
      throw InputError(path_, "sample " +
                                  std::to_string(position_ + static_cast<std::int64_t>(frame)) +
                                  " (at " + std::to_string(at / info_.sample_rate) +
                                  " s) is not a finite number: the file is corrupt");
    }
    mono[frame] = sum * scale;
  }
  position_ += got;
  return frames;
}

}  // namespace dancevo::audio
