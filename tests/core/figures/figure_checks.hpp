#pragma once
// Shared by the figures tests: the songs they draw, and a check that a call
// throws a given exception type whose message says a given thing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "song/song.hpp"

namespace dancevo::figures::testing {

inline const std::filesystem::path kSamples =
    std::filesystem::path(DANCEVO_TEST_DATA) / ".." / ".." / "samples";

// The demo song, heard once per test binary (hearing it takes most of the time).
inline const song::Heard& demo_audio(bool traces) {
  const auto hear = [](bool keep) {
    song::ListenOptions options;
    options.keep_traces = keep;
    return song::listen(kSamples / "demo_dnb.wav", options);
  };
  static const song::Heard with = hear(true);
  static const song::Heard without = hear(false);
  return traces ? with : without;
}

inline const song::Heard& demo_midi() {
  static const song::Heard heard = song::listen(kSamples / "demo_dnb.mid");
  return heard;
}

// Runs `call`, expecting an `Error` whose what() contains `says`.
template <typename Error, typename Call>
void expect_error(Call&& call, const std::string& says) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one saying \"" << says << "\"";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(says), std::string::npos)
        << "the message \"" << error.what() << "\" does not say \"" << says << "\"";
  }
}

}  // namespace dancevo::figures::testing
