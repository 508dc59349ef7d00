#include "grounding/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dancevo::grounding {

namespace {

// One pass of the look-ahead follower (GROUNDING.md, "Up and down"): z tracks
// g frame by frame, its velocity changing by at most bend.down downward and
// bend.up upward per frame, and never takes a step after which it could not
// stay above g by accelerating upward at bend.up from then on. So z >= g and
// every second difference is in [-bend.down, bend.up]. (Reversed in time a
// sequence keeps its second differences, so the backward pass takes the same
// bounds.)
std::vector<double> follow_above(const std::vector<double>& g, Bend bend) {
  const double a = bend.up;
  const std::size_t n = g.size();
  std::vector<double> z(n);
  if (n == 0) return z;
  // The highest g from each frame on: beyond the frames where even that is
  // out of reach of a climb at `a`, nothing can constrain the step.
  std::vector<double> highest_after(n + 1, -INFINITY);
  for (std::size_t f = n; f-- > 0;) highest_after[f] = std::max(g[f], highest_after[f + 1]);
  // The least step change u at a state (height, velocity) at frame f that
  // still lets z stay above g: for every j >= 1,
  //   height + velocity j + u j + a j (j - 1) / 2 >= g[f + j].
  const auto least_change = [&](std::size_t f, double height, double velocity, double floor_u) {
    double u = floor_u;
    for (std::size_t j = 1; f + j < n; ++j) {
      const double jj = static_cast<double>(j);
      // Bounds this frame's and every later frame's demand (it only falls with j).
      const double reach_bound =
          std::max(0.0, highest_after[f + j] - height) / jj - velocity - 0.5 * a * (jj - 1.0);
      if (reach_bound <= u) break;
      u = std::max(u, (g[f + j] - height) / jj - velocity - 0.5 * a * (jj - 1.0));
    }
    return u;
  };
  z[0] = g[0];
  // The velocity into frame 0 is free: g's own, raised if g climbs faster
  // right away than a climb at `a` could follow.
  double velocity = n > 1 ? g[1] - g[0] : 0.0;
  velocity += std::max(0.0, least_change(0, z[0], velocity, -INFINITY));
  for (std::size_t f = 0; f + 1 < n; ++f) {
    const double wanted = g[f + 1] - z[f] - velocity;  // lands on g next frame
    const double u = least_change(f, z[f], velocity, std::clamp(wanted, -bend.down, a));
    if (u == wanted) {
      z[f + 1] = g[f + 1];  // exactly, so that a path along g does not drift by rounding
    } else {
      z[f + 1] = z[f] + velocity + u;
    }
    velocity = z[f + 1] - z[f];
  }
  return z;
}

// The parabola through (i, y[i]) and (j, y[j]) with second difference `bend`,
// at i <= f <= j: the chord less bend/2 (f - i)(j - f). Only local
// differences, never y(f) - a f^2 / 2 itself, which would lose millimetres
// to the size of f^2 over a long song.
double arc(const std::vector<double>& y, std::size_t i, std::size_t j, std::size_t f, double bend) {
  if (i == j) return y[i];
  const double t = static_cast<double>(f - i) / static_cast<double>(j - i);
  return (1.0 - t) * y[i] + t * y[j] -
         0.5 * bend * static_cast<double>(f - i) * static_cast<double>(j - f);
}

// The least z >= y whose second differences are all <= a: the upper concave
// hull of y(f) - a f^2 / 2, plus a f^2 / 2 (Andrew's monotone chain, with
// each straight hull edge drawn as an arc of bend a). Where z = y the second
// difference is at least y's; elsewhere it is a.
std::vector<double> concave_cover(const std::vector<double>& y, double a) {
  const std::size_t n = y.size();
  std::vector<std::size_t> kept;
  kept.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    while (kept.size() >= 2) {
      const std::size_t k = kept.back(), i = kept[kept.size() - 2];
      if (y[k] > arc(y, i, j, k, a)) break;  // k sticks out above: it stays on the hull
      kept.pop_back();
    }
    kept.push_back(j);
  }
  std::vector<double> z(y);
  for (std::size_t s = 0; s + 1 < kept.size(); ++s)
    for (std::size_t f = kept[s] + 1; f < kept[s + 1]; ++f)
      z[f] = std::max(y[f], arc(y, kept[s], kept[s + 1], f, a));
  return z;
}

}  // namespace

void bounded_bend_above(std::span<const double> g, Bend bend, std::span<double> out) {
  if (out.size() != g.size()) throw std::invalid_argument("bounded_bend_above: sizes differ");
  if (!(bend.down >= 0.0 && bend.up >= 0.0))
    throw std::invalid_argument("bounded_bend_above: the bend's bounds must be >= 0");
  if (g.empty()) return;
  const std::vector<double> ahead = follow_above({g.begin(), g.end()}, bend);
  std::vector<double> behind = follow_above({g.rbegin(), g.rend()}, bend);
  std::reverse(behind.begin(), behind.end());
  // Both follow g, one looking ahead, one looking back; their higher one is
  // still above g with second differences >= -bend.down (a maximum never
  // bends down more than its parts), and the cover bounds them by bend.up from
  // above too.
  std::vector<double> higher(g.size());
  for (std::size_t f = 0; f < g.size(); ++f) higher[f] = std::max(ahead[f], behind[f]);
  const std::vector<double> z = concave_cover(higher, bend.up);
  std::copy(z.begin(), z.end(), out.begin());
}

void bounded_bend_below(std::span<const double> g, Bend bend, std::span<double> out) {
  std::vector<double> negated(g.size());
  for (std::size_t f = 0; f < g.size(); ++f) negated[f] = -g[f];
  bounded_bend_above(negated, Bend{bend.up, bend.down}, out);
  for (double& z : out) z = -z;
}

void limit_changes(std::span<const double> v, std::size_t dims, double a, std::span<double> out) {
  if (dims == 0 || v.size() % dims != 0 || out.size() != v.size())
    throw std::invalid_argument("limit_changes: v must be frames x dims, out the same");
  if (!(a >= 0.0)) throw std::invalid_argument("limit_changes: a must be >= 0");
  const std::size_t frames = v.size() / dims;
  if (frames == 0) return;
  std::vector<double> forward(v.size()), backward(v.size()), change(dims);
  // step(from, want, to): `to` is `from` moved toward `want` by at most a.
  const auto step = [&](const double* from, const double* want, double* to) {
    double length = 0.0;
    for (std::size_t d = 0; d < dims; ++d) {
      change[d] = want[d] - from[d];
      length += change[d] * change[d];
    }
    length = std::sqrt(length);
    const double keep = length > a ? a / length : 1.0;
    for (std::size_t d = 0; d < dims; ++d)
      to[d] = keep == 1.0 ? want[d] : from[d] + keep * change[d];
  };
  std::copy(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(dims), forward.begin());
  for (std::size_t f = 1; f < frames; ++f)
    step(&forward[(f - 1) * dims], &v[f * dims], &forward[f * dims]);
  const std::size_t last = (frames - 1) * dims;
  std::copy(v.begin() + static_cast<std::ptrdiff_t>(last), v.end(),
            backward.begin() + static_cast<std::ptrdiff_t>(last));
  for (std::size_t f = frames - 1; f-- > 0;)
    step(&backward[(f + 1) * dims], &v[f * dims], &backward[f * dims]);
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = 0.5 * (forward[i] + backward[i]);
}

}  // namespace dancevo::grounding
