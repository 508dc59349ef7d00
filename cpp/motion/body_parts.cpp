#include "motion/body_parts.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace dancevo::motion {

namespace {

constexpr std::array<std::string_view, 2> kHead{"neck", "head"};
constexpr std::array<std::string_view, 3> kTorso{"hips", "spine", "chest"};
constexpr std::array<std::string_view, 3> kArmL{"upper_arm.L", "forearm.L", "hand.L"};
constexpr std::array<std::string_view, 3> kArmR{"upper_arm.R", "forearm.R", "hand.R"};
constexpr std::array<std::string_view, 3> kLegL{"thigh.L", "shin.L", "foot.L"};
constexpr std::array<std::string_view, 3> kLegR{"thigh.R", "shin.R", "foot.R"};

constexpr std::array<BodyPart, 6> kParts{{{"head", kHead},
                                          {"torso", kTorso},
                                          {"arm.L", kArmL},
                                          {"arm.R", kArmR},
                                          {"leg.L", kLegL},
                                          {"leg.R", kLegR}}};

// The parts a name stands for: one part, or a group of them.
std::vector<std::string_view> expand(std::string_view name) {
  if (name == "arms") return {"arm.L", "arm.R"};
  if (name == "legs") return {"leg.L", "leg.R"};
  if (name == "all") {
    std::vector<std::string_view> all;
    for (const auto& part : kParts) all.push_back(part.name);
    return all;
  }
  for (const auto& part : kParts)
    if (part.name == name) return {part.name};
  std::string known;
  for (const auto known_name : body_part_names())
    known += (known.empty() ? "" : ", ") + std::string(known_name);
  throw std::invalid_argument("unknown body part '" + std::string(name) + "' (choose " + known +
                              ")");
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

const BodyPart* part_of_bone(std::string_view bone) {
  for (const auto& part : kParts)
    if (std::find(part.bones.begin(), part.bones.end(), bone) != part.bones.end()) return &part;
  return nullptr;
}

}  // namespace

std::span<const BodyPart> body_parts() noexcept { return kParts; }

std::vector<std::string_view> body_part_names() {
  std::vector<std::string_view> names;
  for (const auto& part : kParts) names.push_back(part.name);
  for (const std::string_view group : {"arms", "legs", "all"}) names.push_back(group);
  return names;
}

std::vector<std::size_t> part_channels(const ChannelMap& map, std::string_view parts) {
  std::vector<std::string_view> chosen;
  while (true) {
    const std::size_t comma = parts.find(',');
    const std::string_view name = trimmed(parts.substr(0, comma));
    if (name.empty()) throw std::invalid_argument("a list of body parts has an empty name");
    for (const auto part : expand(name)) chosen.push_back(part);
    if (comma == std::string_view::npos) break;
    parts.remove_prefix(comma + 1);
  }
  std::vector<std::size_t> channels;
  for (std::size_t c = 0; c < map.channels.size(); ++c) {
    const BodyPart* part = part_of_bone(map.channels[c].bone);
    if (part == nullptr)
      throw std::invalid_argument("channel " + map.channels[c].name + " is on bone " +
                                  map.channels[c].bone + ", which belongs to no body part");
    if (std::find(chosen.begin(), chosen.end(), part->name) != chosen.end()) channels.push_back(c);
  }
  return channels;
}

std::string part_names(const ChannelMap& map, std::span<const std::size_t> channels) {
  std::vector<bool> held(map.channels.size(), false);
  for (const std::size_t c : channels)
    if (c < held.size()) held[c] = true;
  std::vector<std::string_view> whole;
  for (const auto& part : kParts) {
    bool any = false, all = true;
    for (std::size_t c = 0; c < map.channels.size(); ++c) {
      if (part_of_bone(map.channels[c].bone) != &part) continue;
      any = true;
      all = all && held[c];
    }
    if (any && all) whole.push_back(part.name);
  }
  if (whole.size() == kParts.size()) return "all";
  const auto has = [&](std::string_view name) {
    return std::find(whole.begin(), whole.end(), name) != whole.end();
  };
  std::string names;
  const auto add = [&](std::string_view name) {
    if (!names.empty()) names.push_back(',');
    names.append(name);
  };
  for (const auto& part : kParts) {
    const std::string_view name = part.name;
    if (!has(name)) continue;
    if (name == "arm.L" && has("arm.R"))
      add("arms");
    else if (name == "leg.L" && has("leg.R"))
      add("legs");
    else if (!((name == "arm.R" && has("arm.L")) || (name == "leg.R" && has("leg.L"))))
      add(name);
  }
  return names;
}

}  // namespace dancevo::motion
