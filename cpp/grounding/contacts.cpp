#include "grounding/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grounding/pairs.hpp"

namespace dancevo::grounding {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Heights of a group's points at a pose (3 multiply-adds each: only the
// bottom row of the carrier's turn matters), and their minimum, two pairs at
// a time (pairs.hpp: the same heights and lowest to the bit).
double group_heights(const Body::Group& group, const Body::Pose& pose, double* z) {
  const auto& m = pose.matrices[group.carrier];
  const double base = pose.heads[group.carrier][2], mx = m[6], my = m[7], mz = m[8];
  const double* gx = group.x.data();
  const double* gy = group.y.data();
  const double* gz = group.z.data();
  const std::size_t n = group.x.size();
  const Pair vb{base, base}, vx{mx, mx}, vy{my, my}, vz{mz, mz};
  Pair low0{kInfinity, kInfinity}, low1 = low0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const Pair a = vb + vx * load_pair(gx + i) + vy * load_pair(gy + i) + vz * load_pair(gz + i);
    const Pair b =
        vb + vx * load_pair(gx + i + 2) + vy * load_pair(gy + i + 2) + vz * load_pair(gz + i + 2);
    store_pair(z + i, a);
    store_pair(z + i + 2, b);
    low0 = lowest_of(a, low0);
    low1 = lowest_of(b, low1);
  }
  double low = std::min(std::min(low0[0], low0[1]), std::min(low1[0], low1[1]));
  for (; i < n; ++i) {
    z[i] = base + mx * gx[i] + my * gy[i] + mz * gz[i];
    low = std::min(low, z[i]);
  }
  return low;
}

// The lowest the group's sphere reaches at a pose.
double group_bound(const Body::Group& group, const Body::Pose& pose) {
  const auto& m = pose.matrices[group.carrier];
  const Vec3& c = group.centre;
  return pose.heads[group.carrier][2] + m[6] * c[0] + m[7] * c[1] + m[8] * c[2] - group.radius;
}

// A point's horizontal place at a pose.
std::array<double, 2> place(const Body::Group& group, const Body::Pose& pose, std::size_t i) {
  const auto& m = pose.matrices[group.carrier];
  const Vec3& head = pose.heads[group.carrier];
  const double x = group.x[i], y = group.y[i], z = group.z[i];
  return {head[0] + m[0] * x + m[1] * y + m[2] * z, head[1] + m[3] * x + m[4] * y + m[5] * z};
}

}  // namespace

Contacts find_contacts(const Body& body, std::span<const double> degrees,
                       const GroundingParameters& parameters, bool shifts,
                       const PoseVisitor& visit) {
  const auto make = [&](std::size_t f, Body::Pose& pose) {
    body.pose(degrees.data() + f * motion::kChannelCount, pose);
    if (visit) visit(f, pose);
  };
  return find_contacts(body, degrees.size() / motion::kChannelCount, make, parameters, shifts);
}

namespace {

// What finding a frame's lowest points needs besides its pose: each group's
// point heights (the moves read them) and whether it was looked into.
struct FrameScratch {
  explicit FrameScratch(const Body& body) : heights(body.groups().size()), looked(heights.size()) {
    for (std::size_t g = 0; g < heights.size(); ++g) heights[g].resize(body.groups()[g].x.size());
  }
  std::vector<std::vector<double>> heights;
  std::vector<bool> looked;
};

// Frame f's lowest points (whole body and each part) into `contacts`, from
// its pose alone; returns each part's lowest (+infinity for the rest when it
// is more than the band above the body's lowest).
std::array<double, 3> record_frame(const Body& body, const Body::Pose& now, std::size_t f,
                                   double band, FrameScratch& scratch, Contacts& contacts) {
  const auto& groups = body.groups();
  std::array<double, 3> lowest{kInfinity, kInfinity, kInfinity};
  double best = kInfinity;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Body::Group& group = groups[g];
    const auto part = static_cast<std::size_t>(group.part);
    // The rest of the body matters only within the band above the lowest
    // point: its groups whose sphere stays above that are not looked into.
    scratch.looked[g] = group.part != Part::other || group_bound(group, now) < best + band;
    if (!scratch.looked[g]) continue;
    const double low = group_heights(group, now, scratch.heights[g].data());
    lowest[part] = std::min(lowest[part], low);
    best = std::min(best, low);
  }
  contacts.lowest[f] = best;
  if (lowest[2] > best + band) lowest[2] = kInfinity;
  for (std::size_t part = 0; part < 3; ++part) contacts.part_lowest[part][f] = lowest[part];
  if (const int root_parent = body.root_parent_carrier(); root_parent >= 0)
    std::copy(now.turns[static_cast<std::size_t>(root_parent)].begin(),
              now.turns[static_cast<std::size_t>(root_parent)].end(),
              contacts.root_parent_turn.begin() + static_cast<std::ptrdiff_t>(4 * f));
  return lowest;
}

}  // namespace

Contacts find_contacts(const Body& body, std::size_t frames, const PoseMaker& make,
                       const GroundingParameters& parameters, bool shifts) {
  Contacts contacts;
  contacts.frames = frames;
  contacts.lowest.resize(frames);
  for (auto& part : contacts.part_lowest) part.resize(frames);
  if (shifts)
    for (auto& shift : contacts.shift) shift.assign(2 * frames, 0.0);
  if (body.root_parent_carrier() >= 0) contacts.root_parent_turn.resize(4 * frames);

  const auto& groups = body.groups();
  FrameScratch scratch(body);
  Body::Pose now, before;
  const double band = parameters.contact_band;
  const double patch = parameters.patch_height;

  for (std::size_t f = 0; f < frames; ++f) {
    make(f, now);
    const std::array<double, 3> lowest = record_frame(body, now, f, band, scratch, contacts);

    if (shifts && f > 0) {
      // The patch's move: its points' own moves, weighted 1 at the part's
      // lowest point to 0 at patch_height above it (the same weights before
      // and now, so a foot rolling on its sole has a still patch).
      for (std::size_t part = 0; part < 3; ++part) {
        if (!std::isfinite(lowest[part])) continue;
        double weight = 0.0, dx = 0.0, dy = 0.0;
        for (std::size_t g = 0; g < groups.size(); ++g) {
          const Body::Group& group = groups[g];
          if (static_cast<std::size_t>(group.part) != part || !scratch.looked[g]) continue;
          for (std::size_t i = 0; i < group.x.size(); ++i) {
            const double w = 1.0 - (scratch.heights[g][i] - lowest[part]) / patch;
            if (w <= 0.0) continue;
            const auto at = place(group, now, i);
            const auto was = place(group, before, i);
            dx += w * (at[0] - was[0]);
            dy += w * (at[1] - was[1]);
            weight += w;
          }
        }
        if (weight > 0.0) {
          contacts.shift[part][2 * f] = dx / weight;
          contacts.shift[part][2 * f + 1] = dy / weight;
        }
      }
    }
    std::swap(now, before);
  }
  return contacts;
}

void refind_contacts(const Body& body, std::span<const unsigned char> redo, const PoseMaker& make,
                     const GroundingParameters& parameters, Contacts& contacts) {
  if (redo.size() != contacts.frames || !contacts.shift[0].empty())
    throw std::invalid_argument("refind_contacts: contacts of as many frames, without the moves");
  FrameScratch scratch(body);
  Body::Pose pose;
  for (std::size_t f = 0; f < contacts.frames; ++f) {
    if (!redo[f]) continue;
    make(f, pose);
    record_frame(body, pose, f, parameters.contact_band, scratch, contacts);
  }
}

}  // namespace dancevo::grounding
