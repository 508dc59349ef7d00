#include "midi/drum_hits.hpp"

#include <algorithm>

namespace dancevo::midi {

std::vector<NoteOnset> note_onsets(const MidiFile& song, std::uint8_t channel,
                                   std::span<const std::uint8_t> keys) {
  std::vector<NoteOnset> onsets;
  for (const auto& message : song.messages) {
    if (message.kind != MessageKind::note_on || message.channel != channel) continue;
    if (std::find(keys.begin(), keys.end(), message.data1) == keys.end()) continue;
    onsets.push_back(NoteOnset{message.tick, message.seconds, message.track, message.channel,
                               message.data1, message.data2});
  }
  return onsets;
}

}  // namespace dancevo::midi
