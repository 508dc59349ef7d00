// Fuzzes the Standard MIDI File reader and the four MIDI inputs computed from
// what it read: any bytes must give a song or an InputError, never a crash,
// and every input a song gives must lie in [0, 1].
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "common/errors.hpp"
#include "midi/midi_features.hpp"
#include "midi/smf_reader.hpp"

namespace {
// Songs up to an hour get their inputs computed (155,000 steps); longer ones,
// up to the reader's 24-hour limit, are read only, so that one input stays
// well under a second and the fuzzer keeps exploring.
constexpr double kFeatureSeconds = 3600.0;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const dancevo::midi::MidiFile song = dancevo::midi::parse_smf(bytes, "fuzz.mid");
    if (!(song.end_seconds <= kFeatureSeconds)) return 0;
    const dancevo::InputMatrix inputs = dancevo::midi::midi_features(song);
    if (inputs.values.size() != inputs.steps() * inputs.channels()) std::abort();
    for (const float value : inputs.values) {
      if (!(value >= 0.0f && value <= 1.0f)) std::abort();  // also catches NaN
    }
  } catch (const dancevo::InputError&) {
    // Refused with a message naming the file: what bad input must give.
  }
  return 0;
}
