#pragma once
// A Standard MIDI File reader written for this project (no library): types 0
// and 1 with a ticks-per-quarter-note division. Anything else, and every
// malformed byte, raises dancevo::InputError naming the file and the problem.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

#include "midi/midi_file.hpp"

namespace dancevo::midi {

// Limits that keep a lying or hostile file from costing hours or gigabytes.
inline constexpr double kMaxSongSeconds = 24.0 * 3600.0;
inline constexpr std::uintmax_t kMaxFileBytes = 64u * 1024u * 1024u;

// Reads the whole file, then parses it as parse_smf does.
MidiFile read_smf(const std::filesystem::path& path);

// Parses bytes already in memory; `name_for_errors` only labels error messages
// and MidiFile::source. Track numbers in messages count from 1, byte offsets
// from 0 at the start of `bytes`.
MidiFile parse_smf(std::span<const std::byte> bytes,
                   const std::filesystem::path& name_for_errors = "<memory>");

}  // namespace dancevo::midi
