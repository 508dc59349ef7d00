#pragma once
// Builds Standard MIDI File bytes by hand for the tests: a header, tracks made
// of delta times and events, variable-length quantities. It writes exactly what
// it is told (even nonsense), so bad files are as easy to make as good ones.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace dancevo::midi::testing {

using Bytes = std::vector<std::uint8_t>;

// The SMF variable-length encoding: 7 bits a byte, most significant first.
Bytes vlq(std::uint32_t value);

class TrackBuilder {
 public:
  // Any raw bytes after a delta time: for running status and malformed events.
  TrackBuilder& event(std::uint32_t delta, std::initializer_list<std::uint8_t> bytes);
  TrackBuilder& note_on(std::uint32_t delta, int channel, int key, int velocity);
  TrackBuilder& note_off(std::uint32_t delta, int channel, int key, int velocity = 64);
  TrackBuilder& tempo(std::uint32_t delta, std::uint32_t microseconds_per_quarter);
  // `denominator_power` as in the file: 2 for quarters, 3 for eighths.
  TrackBuilder& time_signature(std::uint32_t delta, int numerator, int denominator_power);
  TrackBuilder& meta(std::uint32_t delta, int type, const Bytes& data);
  TrackBuilder& sysex(std::uint32_t delta, const Bytes& data);  // F0, length, data (ending F7)
  TrackBuilder& end_of_track(std::uint32_t delta = 0);
  TrackBuilder& raw(const Bytes& bytes);  // no delta time

  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
};

Bytes chunk(const std::string& tag, const Bytes& data);
// An MThd chunk; `track_count` as it should be written, true or not.
Bytes header(int format, int track_count, int division);
// A whole file: the header (with the true track count) and one MTrk per track.
Bytes smf(int format, int division, const std::vector<TrackBuilder>& tracks);

std::vector<std::byte> as_bytes(const Bytes& bytes);
Bytes concat(std::initializer_list<Bytes> parts);

}  // namespace dancevo::midi::testing
