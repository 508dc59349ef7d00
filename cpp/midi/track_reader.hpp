#pragma once
// Internal to the reader: the events of one MTrk chunk. Ticks here are the
// track's own running sum of delta times; seconds are filled in later, once the
// tempo changes of every track are known.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "midi/midi_file.hpp"
#include "midi/tempo_map.hpp"

namespace dancevo::midi {

struct TrackContent {
  std::vector<ChannelMessage> messages;
  std::vector<Note> notes;
  std::vector<TempoChange> tempo_changes;
  std::vector<TimeSignature> time_signatures;
  std::uint64_t end_tick = 0;
};

struct TrackLocation {
  std::size_t begin = 0;    // first byte of the chunk's data, as an offset in the file
  std::size_t end = 0;      // one past its last byte
  std::uint16_t index = 0;  // from 0
};

// `file` is the whole file so that error messages can give absolute offsets.
TrackContent read_track(std::span<const std::byte> file, const TrackLocation& where,
                        const std::filesystem::path& name);

}  // namespace dancevo::midi
