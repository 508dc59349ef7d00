// Fuzzes the way a song reaches a dancer: the bytes are written to a file and
// heard through song::listen, as the add-on and the command do (libsndfile
// opens a path, so the file is real). Any bytes must give inputs in [0, 1] or
// an InputError, never a crash. Decoding stops after about a minute of audio
// through the progress callback's cancel, so one input stays fast.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/errors.hpp"
#include "song/song.hpp"

namespace {

// The progress callback runs every 16 blocks of 16384 frames (about 6 s at
// 44.1 kHz); ten calls are about a minute.
constexpr int kProgressCallsAllowed = 10;

std::filesystem::path scratch_file() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("dancevo-fuzz-audio-" + std::to_string(getpid()));
  return path;
}

void write_bytes(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) std::abort();  // the fuzzer itself is broken, not the input
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scratch_file();
  write_bytes(path, data, size);
  int calls = 0;
  dancevo::song::ListenOptions options;
  options.progress = [&calls](double done) {
    if (!(done >= 0.0 && done <= 1.0)) std::abort();
    return ++calls <= kProgressCallsAllowed;
  };
  try {
    const dancevo::song::Heard heard = dancevo::song::listen(path, options);
    const auto& inputs = heard.inputs;
    if (inputs.values.size() != inputs.steps() * inputs.channels()) std::abort();
    for (const float value : inputs.values) {
      if (!(value >= 0.0f && value <= 1.0f)) std::abort();  // also catches NaN
    }
  } catch (const dancevo::InputError&) {
    // Refused with a message naming the file: what bad input must give.
  } catch (const std::runtime_error& error) {
    if (std::string(error.what()) != "cancelled") throw;  // only our own cancel is expected
  }
  return 0;
}
