#include "grounding/support.hpp"

#include "grounding/envelope.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dancevo::grounding {

namespace {

constexpr std::uint8_t kLeft = 0, kRight = 1, kOther = 2;

// How many frames each foot stays within the band from each frame on (0 when
// it is out): the grounding knows the whole dance, so a foot about to lift
// gives the weight away before it moves.
std::array<std::vector<std::size_t>, 2> remaining_contact(const Contacts& c,
                                                          const GroundingParameters& p) {
  std::array<std::vector<std::size_t>, 2> remaining;
  for (std::size_t foot = 0; foot < 2; ++foot) {
    remaining[foot].assign(c.frames + 1, 0);
    for (std::size_t f = c.frames; f-- > 0;)
      if (c.part_lowest[foot][f] - c.lowest[f] <= p.contact_band)
        remaining[foot][f] = 1 + remaining[foot][f + 1];
  }
  return remaining;
}

// The support at frame f, given the one before (or none, at f = 0): a foot
// within the band that is lower than the other by takeover_margin; of two
// feet level within it, the one staying on the floor longer (the one before
// on a tie); the rest of the body when neither foot is within the band.
std::uint8_t next_support(const Contacts& c, const std::array<std::vector<std::size_t>, 2>& stays,
                          std::size_t f, int before, const GroundingParameters& p) {
  const double lowest = c.lowest[f];
  const std::array<double, 2> above{c.part_lowest[kLeft][f] - lowest,
                                    c.part_lowest[kRight][f] - lowest};
  const std::array<bool, 2> in{above[kLeft] <= p.contact_band, above[kRight] <= p.contact_band};
  if (!in[kLeft] && !in[kRight]) return kOther;
  if (in[kLeft] != in[kRight]) return in[kLeft] ? kLeft : kRight;
  if (above[kLeft] + p.takeover_margin < above[kRight]) return kLeft;
  if (above[kRight] + p.takeover_margin < above[kLeft]) return kRight;
  if (stays[kLeft][f] != stays[kRight][f])
    return stays[kLeft][f] > stays[kRight][f] ? kLeft : kRight;
  if (before == kLeft || before == kRight) return static_cast<std::uint8_t>(before);
  return above[kLeft] <= above[kRight] ? kLeft : kRight;
}

}  // namespace

Support find_support(const Contacts& contacts, double fps, const GroundingParameters& p) {
  const std::size_t frames = contacts.frames;
  Support support;
  support.part.resize(frames);
  support.wanted_move.assign(2 * frames, 0.0);
  const double blend_frames = std::max(1.0, std::round(p.handover_seconds * fps));
  std::array<double, 3> weight{}, from{};
  double progress = 1.0;  // of the hand-over in progress, 1 when none is
  int current = -1;
  const auto stays = remaining_contact(contacts, p);
  for (std::size_t f = 0; f < frames; ++f) {
    const std::uint8_t next = next_support(contacts, stays, f, current, p);
    if (static_cast<int>(next) != current) {
      from = weight;
      if (current < 0) from = {};  // the first frame: no hand-over
      progress = current < 0 ? 1.0 : 0.0;
      current = next;
    }
    progress = std::min(1.0, progress + 1.0 / blend_frames);
    for (std::size_t part = 0; part < 3; ++part) {
      const double to = part == static_cast<std::size_t>(current) ? 1.0 : 0.0;
      weight[part] = from[part] + (to - from[part]) * progress;
    }
    support.part[f] = next;
    if (f == 0 || contacts.shift[0].empty()) continue;  // no moves: wanted_move stays 0
    for (std::size_t d = 0; d < 2; ++d) {
      double move = 0.0;
      for (std::size_t part = 0; part < 3; ++part)
        move -= weight[part] * contacts.shift[part][2 * f + d];
      support.wanted_move[2 * f + d] = move;
    }
  }
  return support;
}

std::vector<double> path_across(const std::vector<double>& wanted, double fps,
                                const GroundingParameters& p) {
  const std::size_t frames = wanted.size() / 2;
  std::vector<double> moves(wanted.size());
  limit_changes(wanted, 2, p.max_horizontal_acceleration / (fps * fps), moves);
  std::vector<double> path(wanted.size(), 0.0);
  const double fastest = p.max_pull_speed / fps;
  const double pull_change = p.pull_acceleration / (fps * fps);
  const double rate = 1.0 / (p.pull_seconds * fps);
  double x = 0.0, y = 0.0, ux = 0.0, uy = 0.0;
  for (std::size_t f = 1; f < frames; ++f) {
    const double away = std::hypot(x, y);
    double want_x = 0.0, want_y = 0.0;
    if (away > p.lane_radius) {
      const double speed = std::min(fastest, (away - p.lane_radius) * rate);
      want_x = -x / away * speed;
      want_y = -y / away * speed;
    }
    const double cx = want_x - ux, cy = want_y - uy, change = std::hypot(cx, cy);
    const double keep = change > pull_change ? pull_change / change : 1.0;
    ux += keep * cx;
    uy += keep * cy;
    x += moves[2 * f] + ux;
    y += moves[2 * f + 1] + uy;
    path[2 * f] = x;
    path[2 * f + 1] = y;
  }
  return path;
}

}  // namespace dancevo::grounding
