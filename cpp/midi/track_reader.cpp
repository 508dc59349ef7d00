#include "midi/track_reader.hpp"

#include <array>
#include <cstdio>
#include <string>

#include "common/errors.hpp"

namespace dancevo::midi {

namespace {

std::string hex_byte(std::uint8_t value) {
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "0x%02X", value);
  return text.data();
}

const char* message_name(std::uint8_t status) {
  switch (status >> 4) {
    case 0x8:
      return "note-off message";
    case 0x9:
      return "note-on message";
    case 0xA:
      return "polyphonic pressure message";
    case 0xB:
      return "control change message";
    case 0xC:
      return "program change message";
    case 0xD:
      return "channel pressure message";
    default:
      return "pitch bend message";
  }
}

// Program change and channel pressure carry one data byte, the others two.
bool has_two_data_bytes(std::uint8_t status) {
  const int kind = status >> 4;
  return kind != 0xC && kind != 0xD;
}

class TrackReader {
 public:
  TrackReader(std::span<const std::byte> file, const TrackLocation& where,
              const std::filesystem::path& name)
      : file_(file), position_(where.begin), end_(where.end), track_(where.index), name_(name) {
    open_notes_.resize(16 * 128);
  }

  TrackContent read() {
    bool ended = false;
    while (position_ < end_ && !ended) {
      tick_ += read_quantity("delta time");
      ended = read_event();
    }
    // Without an end-of-track event (a common slip of writers) the track ends
    // at its last event; any bytes after end-of-track are ignored.
    content_.end_tick = tick_;
    end_hanging_notes();
    return std::move(content_);
  }

 private:
  std::string track_label() const { return "track " + std::to_string(track_ + 1); }
  std::string at(std::size_t offset) const {
    return track_label() + " at byte " + std::to_string(offset);
  }
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(name_, problem); }

  std::uint8_t next_byte(const char* inside) {
    if (position_ >= end_) {
      fail(track_label() + " ends in the middle of a " + inside + " at byte " +
           std::to_string(position_));
    }
    return std::to_integer<std::uint8_t>(file_[position_++]);
  }

  // A variable-length quantity: 7 bits a byte, high bit set on all but the
  // last, at most 4 bytes (so at most 0x0FFFFFFF).
  std::uint32_t read_quantity(const char* what) {
    const std::size_t start = position_;
    std::uint32_t value = 0;
    for (int count = 0; count < 4; ++count) {
      if (position_ >= end_) {
        fail("truncated variable-length quantity (" + std::string(what) + ") in " + track_label() +
             " at byte " + std::to_string(start));
      }
      const auto byte = std::to_integer<std::uint8_t>(file_[position_++]);
      value = (value << 7) | (byte & 0x7Fu);
      if ((byte & 0x80u) == 0) return value;
    }
    fail("variable-length quantity (" + std::string(what) + ") longer than 4 bytes in " +
         track_label() + " at byte " + std::to_string(start));
  }

  std::uint8_t read_data_byte(std::uint8_t status) {
    const std::size_t offset = position_;
    const std::uint8_t byte = next_byte(message_name(status));
    if (byte & 0x80u) {
      fail(at(offset) + ": expected a data byte of a " + message_name(status) + ", found " +
           hex_byte(byte));
    }
    return byte;
  }

  // The length of a sysex or meta event, checked against the chunk's end
  // before anything is skipped or read.
  std::size_t read_length(const std::string& what, std::size_t event_offset) {
    const std::uint32_t length = read_quantity("event length");
    if (length > end_ - position_) {
      fail(what + " length " + std::to_string(length) + " runs past the end of " + track_label() +
           " (event at byte " + std::to_string(event_offset) + ", chunk ends at byte " +
           std::to_string(end_) + ")");
    }
    return length;
  }

  // Returns true at end-of-track.
  bool read_event() {
    const std::size_t offset = position_;
    const std::uint8_t first = next_byte("event");
    std::uint8_t status = first;
    if (first < 0x80) {
      // Running status: the byte is the first data byte of a repeat of the
      // last channel message's status.
      if (running_status_ == 0) {
        fail(at(offset) + ": data byte " + hex_byte(first) +
             " where a status byte was expected (no running status in force)");
      }
      status = running_status_;
      --position_;
    } else if (first < 0xF0) {
      running_status_ = first;
    }

    if (status < 0xF0) {
      read_channel_message(status);
      return false;
    }
    if (status == 0xF0 || status == 0xF7) {
      // Sysex, or an escape of raw bytes: nothing a dancer hears. Running
      // status is left as it was: some writers rely on it surviving.
      position_ += read_length("sysex event", offset);
      return false;
    }
    if (status == 0xFF) return read_meta_event(offset);
    fail(at(offset) + ": status " + hex_byte(status) + " is not allowed in a MIDI file");
  }

  void read_channel_message(std::uint8_t status) {
    ChannelMessage message;
    message.tick = tick_;
    message.track = track_;
    message.kind = static_cast<MessageKind>(status >> 4);
    message.channel = status & 0x0Fu;
    message.data1 = read_data_byte(status);
    if (has_two_data_bytes(status)) message.data2 = read_data_byte(status);
    if (message.kind == MessageKind::note_on && message.data2 == 0) {
      message.kind = MessageKind::note_off;
    }
    if (message.kind == MessageKind::note_on) start_note(message);
    if (message.kind == MessageKind::note_off) release_note(message);
    content_.messages.push_back(message);
  }

  // The notes sounding on one channel and key, oldest first. Released ones are
  // skipped by moving `oldest` rather than erased, so that a hostile file with
  // millions of overlapping notes on one key still reads in linear time.
  struct SoundingNotes {
    std::vector<std::size_t> notes;
    std::size_t oldest = 0;
  };

  SoundingNotes& open_notes_of(const ChannelMessage& message) {
    return open_notes_[message.channel * 128u + message.data1];
  }

  void start_note(const ChannelMessage& message) {
    Note note;
    note.track = track_;
    note.channel = message.channel;
    note.key = message.data1;
    note.velocity = message.data2;
    note.start_tick = tick_;
    note.end_tick = tick_;
    open_notes_of(message).notes.push_back(content_.notes.size());
    content_.notes.push_back(note);
  }

  void release_note(const ChannelMessage& message) {
    // The oldest sounding note on this key ends first; a release with none
    // sounding is kept as a message and otherwise ignored.
    auto& open = open_notes_of(message);
    if (open.oldest == open.notes.size()) return;
    content_.notes[open.notes[open.oldest++]].end_tick = tick_;
    if (open.oldest == open.notes.size()) open = SoundingNotes{};
  }

  void end_hanging_notes() {
    for (auto& open : open_notes_) {
      for (std::size_t i = open.oldest; i < open.notes.size(); ++i) {
        content_.notes[open.notes[i]].end_tick = content_.end_tick;
        content_.notes[open.notes[i]].released = false;
      }
      open = SoundingNotes{};
    }
  }

  bool read_meta_event(std::size_t offset) {
    const std::uint8_t type = next_byte("meta event");
    const std::size_t length = read_length("meta event " + hex_byte(type), offset);
    const std::size_t data = position_;
    position_ += length;
    auto byte_at = [&](std::size_t i) { return std::to_integer<std::uint8_t>(file_[data + i]); };
    switch (type) {
      case 0x2F:
        return true;
      case 0x51: {
        if (length != 3) {
          fail("tempo event in " + at(offset) + " has length " + std::to_string(length) +
               " (must be 3)");
        }
        const std::uint32_t tempo =
            (std::uint32_t{byte_at(0)} << 16) | (std::uint32_t{byte_at(1)} << 8) | byte_at(2);
        if (tempo == 0) fail("tempo of 0 microseconds per quarter note in " + at(offset));
        content_.tempo_changes.push_back(TempoChange{tick_, tempo});
        return false;
      }
      case 0x58: {
        if (length != 4) {
          fail("time signature event in " + at(offset) + " has length " + std::to_string(length) +
               " (must be 4)");
        }
        const std::uint8_t numerator = byte_at(0);
        const std::uint8_t denominator_power = byte_at(1);
        if (numerator == 0) fail("time signature with numerator 0 in " + at(offset));
        if (denominator_power > 7) {
          fail("time signature denominator 2^" + std::to_string(denominator_power) + " in " +
               at(offset) + " is too small a note value (at most 2^7 = 128)");
        }
        content_.time_signatures.push_back(
            TimeSignature{tick_, numerator, static_cast<std::uint8_t>(1u << denominator_power)});
        return false;
      }
      default:
        return false;  // text, key signature, markers...: nothing a dancer hears
    }
  }

  std::span<const std::byte> file_;
  std::size_t position_;
  std::size_t end_;
  std::uint16_t track_;
  const std::filesystem::path& name_;
  std::uint64_t tick_ = 0;
  std::uint8_t running_status_ = 0;
  std::vector<SoundingNotes> open_notes_;  // 16 channels x 128 keys
  TrackContent content_;
};

}  // namespace

TrackContent read_track(std::span<const std::byte> file, const TrackLocation& where,
                        const std::filesystem::path& name) {
  return TrackReader(file, where, name).read();
}

}  // namespace dancevo::midi
