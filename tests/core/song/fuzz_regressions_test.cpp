// Replays the songs the audio fuzzer (tests/fuzz/fuzz_audio.cpp) found trouble
// with, kept in tests/data/fuzz-regressions/audio/: each must be heard through
// song::listen with every input in [0, 1], or refused with an InputError
// naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "common/errors.hpp"
#include "song/song.hpp"

namespace dancevo::song {
namespace {

namespace fs = std::filesystem;

TEST(SongFuzzRegressions, EverySongIsHeardOrRefused) {
  const fs::path dir = fs::path(DANCEVO_TEST_DATA) / "fuzz-regressions" / "audio";
  std::vector<fs::path> songs;
  for (const auto& entry : fs::directory_iterator(dir)) songs.push_back(entry.path());
  ASSERT_FALSE(songs.empty());
  for (const auto& song : songs) {
    try {
      const Heard heard = listen(song);
      for (const float value : heard.inputs.values) {
        ASSERT_TRUE(value >= 0.0f && value <= 1.0f) << song << ": " << value;
      }
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), song) << error.what();
    }
  }
}

// An Ogg file whose Vorbis headers are broken: libsndfile refuses it (and, in
// its 1.2.0, leaks the vorbis_info it made: see tests/fuzz/lsan.supp).
TEST(SongFuzzRegressions, ABrokenVorbisHeaderIsRefused) {
  const fs::path song =
      fs::path(DANCEVO_TEST_DATA) / "fuzz-regressions" / "audio" / "broken_vorbis_header.ogg";
  try {
    listen(song);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), song);
    EXPECT_EQ(error.problem().rfind("is not a WAV, FLAC, OGG/Vorbis or MP3 file", 0), 0u)
        << error.what();
  }
}

}  // namespace
}  // namespace dancevo::song
