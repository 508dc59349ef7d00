#include "formats/input_kinds.hpp"

#include "motion/channel_map.hpp"

namespace dancevo::formats {

std::string_view input_kind_name(InputKind kind) noexcept {
  return kind == InputKind::midi ? "midi" : "audio";
}

std::optional<InputKind> input_kind_from_name(std::string_view name) noexcept {
  if (name == "audio") return InputKind::audio;
  if (name == "midi") return InputKind::midi;
  return std::nullopt;
}

std::size_t standard_input_count(InputKind kind) noexcept {
  return kind == InputKind::midi ? 4 : 16;
}

neat::GenomeShape dancer_shape(InputKind kind) noexcept {
  return {standard_input_count(kind), motion::kChannelCount};
}

}  // namespace dancevo::formats
