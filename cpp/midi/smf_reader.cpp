#include "midi/smf_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <system_error>

#include "common/errors.hpp"
#include "midi/track_reader.hpp"

namespace dancevo::midi {

namespace {

constexpr std::size_t kChunkHeaderBytes = 8;

std::uint32_t big_endian(std::span<const std::byte> bytes, std::size_t offset, std::size_t count) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    value = (value << 8) | std::to_integer<std::uint32_t>(bytes[offset + i]);
  }
  return value;
}

bool has_tag(std::span<const std::byte> bytes, std::size_t offset, const char* tag) {
  for (std::size_t i = 0; i < 4; ++i) {
    if (std::to_integer<char>(bytes[offset + i]) != tag[i]) return false;
  }
  return true;
}

// A chunk's type as text, with bytes that are not printable shown in hex so
// that a garbage chunk type stays readable in the message.
std::string printable_tag(std::span<const std::byte> bytes, std::size_t offset) {
  std::string text;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto c = std::to_integer<unsigned char>(bytes[offset + i]);
    if (c >= 0x20 && c < 0x7F) {
      text += static_cast<char>(c);
    } else {
      std::array<char, 8> hex{};
      std::snprintf(hex.data(), hex.size(), "\\x%02X", c);
      text += hex.data();
    }
  }
  return text;
}

std::string file_size_note(std::size_t size) {
  return "(file has " + std::to_string(size) + " bytes)";
}

struct Header {
  int format = 0;
  std::uint16_t track_count = 0;
  std::uint16_t ticks_per_quarter = 0;
  std::size_t first_chunk = 0;
};

Header read_header(std::span<const std::byte> bytes, const std::filesystem::path& name) {
  if (bytes.empty()) throw InputError(name, "empty file");
  if (bytes.size() < 4 || !has_tag(bytes, 0, "MThd")) {
    throw InputError(name, "not a MIDI file (no MThd header)");
  }
  if (bytes.size() < 14) {
    throw InputError(name, "file ends inside the MThd header " + file_size_note(bytes.size()));
  }
  const std::uint32_t length = big_endian(bytes, 4, 4);
  if (length < 6) {
    throw InputError(name,
                     "MThd header length " + std::to_string(length) + " is too short (must be 6)");
  }
  if (length > bytes.size() - kChunkHeaderBytes) {
    throw InputError(name, "MThd header length " + std::to_string(length) +
                               " runs past the end of the file " + file_size_note(bytes.size()));
  }
  Header header;
  const std::uint32_t format = big_endian(bytes, 8, 2);
  header.track_count = static_cast<std::uint16_t>(big_endian(bytes, 10, 2));
  const std::uint32_t division = big_endian(bytes, 12, 2);
  header.first_chunk =
      kChunkHeaderBytes + length;  // a longer header is allowed: the rest is skipped

  if (format == 2) {
    throw InputError(name, "MIDI type 2 is not supported (its tracks are independent songs)");
  }
  if (format > 2) {
    throw InputError(name,
                     "unknown MIDI type " + std::to_string(format) + " (only 0 and 1 are read)");
  }
  header.format = static_cast<int>(format);
  if (division & 0x8000u) {
    // The high byte is minus the frames per second, the low byte ticks per frame.
    const int frames = 256 - static_cast<int>(division >> 8);
    throw InputError(name, "SMPTE time division (" + std::to_string(frames) +
                               " frames per second, " + std::to_string(division & 0xFFu) +
                               " ticks per frame) is not supported: only ticks per quarter note");
  }
  if (division == 0)
    throw InputError(name, "division is 0 (ticks per quarter note must be at least 1)");
  header.ticks_per_quarter = static_cast<std::uint16_t>(division);
  if (header.track_count == 0) throw InputError(name, "the MThd header declares 0 tracks");
  if (header.format == 0 && header.track_count != 1) {
    throw InputError(name, "MIDI type 0 must have exactly 1 track, but the header declares " +
                               std::to_string(header.track_count));
  }
  return header;
}

std::vector<TrackContent> read_tracks(std::span<const std::byte> bytes, const Header& header,
                                      const std::filesystem::path& name) {
  std::vector<TrackContent> tracks;
  std::size_t position = header.first_chunk;
  // Stops after the declared number of tracks: bytes after them are ignored.
  while (tracks.size() < header.track_count) {
    const std::string track_number = std::to_string(tracks.size() + 1);
    if (position >= bytes.size()) {
      throw InputError(name, "the header declares " + std::to_string(header.track_count) +
                                 " tracks but the file ends after " +
                                 std::to_string(tracks.size()) + " " +
                                 file_size_note(bytes.size()));
    }
    if (bytes.size() - position < kChunkHeaderBytes) {
      throw InputError(name, "file ends inside a chunk header at byte " + std::to_string(position) +
                                 " " + file_size_note(bytes.size()));
    }
    const bool is_track = has_tag(bytes, position, "MTrk");
    const std::uint32_t length = big_endian(bytes, position + 4, 4);
    const std::size_t data = position + kChunkHeaderBytes;
    if (length > bytes.size() - data) {
      const std::string chunk = is_track ? "track " + track_number + " chunk"
                                         : "chunk '" + printable_tag(bytes, position) +
                                               "' at byte " + std::to_string(position);
      throw InputError(name, chunk + " length " + std::to_string(length) +
                                 " runs past the end of the file " + file_size_note(bytes.size()));
    }
    if (is_track) {
      const TrackLocation where{data, data + length, static_cast<std::uint16_t>(tracks.size())};
      tracks.push_back(read_track(bytes, where, name));
    }  // any other chunk type is skipped, as the standard asks
    position = data + length;
  }
  return tracks;
}

template <typename T, typename Tick>
void sort_by_tick(std::vector<T>& items, Tick tick_of) {
  std::stable_sort(items.begin(), items.end(),
                   [&](const T& a, const T& b) { return tick_of(a) < tick_of(b); });
}

std::vector<TimeSignature> merge_time_signatures(std::vector<TimeSignature> all) {
  sort_by_tick(all, [](const TimeSignature& s) { return s.tick; });
  std::vector<TimeSignature> merged{TimeSignature{}};  // 4/4 until the song says otherwise
  for (const auto& signature : all) {
    if (signature.tick == merged.back().tick) {
      merged.back() = signature;
    } else {
      merged.push_back(signature);
    }
  }
  return merged;
}

MidiFile merge(const std::vector<TrackContent>& tracks, const Header& header,
               const std::filesystem::path& name) {
  MidiFile song;
  song.source = name;
  song.format = header.format;
  song.ticks_per_quarter = header.ticks_per_quarter;
  song.track_count = tracks.size();

  std::vector<TempoChange> tempo_changes;
  std::vector<TimeSignature> time_signatures;
  std::size_t message_count = 0, note_count = 0;
  for (const auto& track : tracks) {
    message_count += track.messages.size();
    note_count += track.notes.size();
  }
  song.messages.reserve(message_count);
  song.notes.reserve(note_count);
  for (const auto& track : tracks) {
    tempo_changes.insert(tempo_changes.end(), track.tempo_changes.begin(),
                         track.tempo_changes.end());
    time_signatures.insert(time_signatures.end(), track.time_signatures.begin(),
                           track.time_signatures.end());
    song.messages.insert(song.messages.end(), track.messages.begin(), track.messages.end());
    song.notes.insert(song.notes.end(), track.notes.begin(), track.notes.end());
    song.end_tick = std::max(song.end_tick, track.end_tick);
  }
  song.tempo_map = TempoMap(header.ticks_per_quarter, std::move(tempo_changes));
  song.time_signatures = merge_time_signatures(std::move(time_signatures));

  song.end_seconds = song.tempo_map.seconds_at(static_cast<double>(song.end_tick));
  if (song.end_seconds > kMaxSongSeconds) {
    std::array<char, 160> text{};
    std::snprintf(text.data(), text.size(),
                  "the song lasts %.1f s (%.1f hours, ends at tick %llu), more than the 24-hour "
                  "limit",
                  song.end_seconds, song.end_seconds / 3600.0,
                  static_cast<unsigned long long>(song.end_tick));
    throw InputError(name, text.data());
  }

  sort_by_tick(song.messages, [](const ChannelMessage& m) { return m.tick; });
  sort_by_tick(song.notes, [](const Note& n) { return n.start_tick; });
  const auto& tempo = song.tempo_map;
  for (auto& message : song.messages)
    message.seconds = tempo.seconds_at(static_cast<double>(message.tick));
  for (auto& note : song.notes) {
    note.start_seconds = tempo.seconds_at(static_cast<double>(note.start_tick));
    note.end_seconds = tempo.seconds_at(static_cast<double>(note.end_tick));
  }
  return song;
}

}  // namespace

MidiFile parse_smf(std::span<const std::byte> bytes, const std::filesystem::path& name_for_errors) {
  const Header header = read_header(bytes, name_for_errors);
  return merge(read_tracks(bytes, header, name_for_errors), header, name_for_errors);
}

MidiFile read_smf(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status))
    throw InputError(path, "cannot open: no such file");
  if (std::filesystem::is_directory(status))
    throw InputError(path, "is a directory, not a MIDI file");
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(path, "cannot read its size: " + error.message());
  if (size > kMaxFileBytes) {
    throw InputError(path, "file has " + std::to_string(size) +
                               " bytes, more than the 64 MiB limit for a MIDI file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open for reading");
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size())) {
    throw InputError(path, "reading failed after " + std::to_string(in.gcount()) + " bytes");
  }
  return parse_smf(bytes, path);
}

}  // namespace dancevo::midi
