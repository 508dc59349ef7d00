#include "smf_builder.hpp"

namespace dancevo::midi::testing {

namespace {

void append(Bytes& to, const Bytes& more) { to.insert(to.end(), more.begin(), more.end()); }

Bytes big_endian(std::uint32_t value, int count) {
  Bytes bytes;
  for (int shift = 8 * (count - 1); shift >= 0; shift -= 8) {
    bytes.push_back(static_cast<std::uint8_t>(value >> shift));
  }
  return bytes;
}

}  // namespace

Bytes vlq(std::uint32_t value) {
  Bytes reversed{static_cast<std::uint8_t>(value & 0x7F)};
  for (value >>= 7; value != 0; value >>= 7) {
    reversed.push_back(static_cast<std::uint8_t>(0x80 | (value & 0x7F)));
  }
  return Bytes(reversed.rbegin(), reversed.rend());
}

TrackBuilder& TrackBuilder::event(std::uint32_t delta, std::initializer_list<std::uint8_t> bytes) {
  append(bytes_, vlq(delta));
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  return *this;
}

TrackBuilder& TrackBuilder::note_on(std::uint32_t delta, int channel, int key, int velocity) {
  return event(delta, {static_cast<std::uint8_t>(0x90 | channel), static_cast<std::uint8_t>(key),
                       static_cast<std::uint8_t>(velocity)});
}

TrackBuilder& TrackBuilder::note_off(std::uint32_t delta, int channel, int key, int velocity) {
  return event(delta, {static_cast<std::uint8_t>(0x80 | channel), static_cast<std::uint8_t>(key),
                       static_cast<std::uint8_t>(velocity)});
}

TrackBuilder& TrackBuilder::tempo(std::uint32_t delta, std::uint32_t microseconds_per_quarter) {
  return meta(delta, 0x51, big_endian(microseconds_per_quarter, 3));
}

TrackBuilder& TrackBuilder::time_signature(std::uint32_t delta, int numerator,
                                           int denominator_power) {
  return meta(
      delta, 0x58,
      {static_cast<std::uint8_t>(numerator), static_cast<std::uint8_t>(denominator_power), 24, 8});
}

TrackBuilder& TrackBuilder::meta(std::uint32_t delta, int type, const Bytes& data) {
  append(bytes_, vlq(delta));
  bytes_.push_back(0xFF);
  bytes_.push_back(static_cast<std::uint8_t>(type));
  append(bytes_, vlq(static_cast<std::uint32_t>(data.size())));
  append(bytes_, data);
  return *this;
}

TrackBuilder& TrackBuilder::sysex(std::uint32_t delta, const Bytes& data) {
  append(bytes_, vlq(delta));
  bytes_.push_back(0xF0);
  append(bytes_, vlq(static_cast<std::uint32_t>(data.size())));
  append(bytes_, data);
  return *this;
}

TrackBuilder& TrackBuilder::end_of_track(std::uint32_t delta) { return meta(delta, 0x2F, {}); }

TrackBuilder& TrackBuilder::raw(const Bytes& bytes) {
  append(bytes_, bytes);
  return *this;
}

Bytes chunk(const std::string& tag, const Bytes& data) {
  Bytes bytes(tag.begin(), tag.end());
  append(bytes, big_endian(static_cast<std::uint32_t>(data.size()), 4));
  append(bytes, data);
  return bytes;
}

Bytes header(int format, int track_count, int division) {
  return chunk("MThd", concat({big_endian(static_cast<std::uint32_t>(format), 2),
                               big_endian(static_cast<std::uint32_t>(track_count), 2),
                               big_endian(static_cast<std::uint32_t>(division), 2)}));
}

Bytes smf(int format, int division, const std::vector<TrackBuilder>& tracks) {
  Bytes bytes = header(format, static_cast<int>(tracks.size()), division);
  for (const auto& track : tracks) append(bytes, chunk("MTrk", track.bytes()));
  return bytes;
}

std::vector<std::byte> as_bytes(const Bytes& bytes) {
  std::vector<std::byte> out;
  out.reserve(bytes.size());
  for (const auto b : bytes) out.push_back(std::byte{b});
  return out;
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes bytes;
  for (const auto& part : parts) append(bytes, part);
  return bytes;
}

}  // namespace dancevo::midi::testing
