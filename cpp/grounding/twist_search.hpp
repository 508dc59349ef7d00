#pragma once
// The thigh's twist about the hip-to-ankle line (GROUNDING.md, "The leg
// solve"): every twist keeps the ankle on its target; the search finds the
// one nearest the wanted twist whose thigh is within its limits, or, where
// none is, the one whose clamped leg puts the ankle nearest the target. The
// judging of a twist (its limits, its excess, its clamped leg) is the
// caller's; here is only the order the twists are tried in, so that it can be
// tested on its own (tests/core/grounding/twist_search_test.cpp).
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "grounding/leg_geometry.hpp"

namespace dancevo::grounding::twist_search {

using leg_geometry::HalfTurn;

// The outward search's step: 10 degrees of twist, each way, half the turn
// round (18 steps) each way.
inline constexpr double kStepDegrees = 10.0;
inline constexpr int kStepsEachWay = 18;
// Halvings of the step between the last twist outside the limits and the
// first inside: to 0.04 degrees (four, 0.6 degrees, left a held sole
// jittering by a millimetre).
inline constexpr int kHalvings = 8;
// Where none is inside: the excess sampled this many times round the turn
// (every 20 degrees), and narrowings by thirds of the 40 degrees about a
// sample (seven leave 2.3 degrees).
inline constexpr std::size_t kExcessSamples = 18;
inline constexpr int kExcessThirds = 7;
// Excesses closer than this are a tie, settled by the order of the search:
// otherwise the rounding of a rig's scale or axes could choose another turn
// (tests/core/grounding/grounder_test.cpp, a centimetre rig grounding like a
// metre one).
inline constexpr double kExcessTie = 1e-9;
// A clamped leg whose ankle comes within this of its target is kept (metres);
// misses closer than kMissTie are a tie, the twist going less past the limits
// kept.
inline constexpr double kNearEnough = 0.01, kMissTie = 1e-6;

// The step's half-angle (cos, sin), made once.
inline const HalfTurn kStepHalf{std::cos(0.5 * (kStepDegrees / leg_geometry::kDegrees)),
                                std::sin(0.5 * (kStepDegrees / leg_geometry::kDegrees))};

// `h` turned by the step, upward or downward (no sine or cosine a step).
inline HalfTurn step(const HalfTurn& h, bool upward) {
  const double cd = kStepHalf.c, sd = kStepHalf.s;
  return upward ? HalfTurn{h.c * cd - h.s * sd, h.s * cd + h.c * sd}
                : HalfTurn{h.c * cd + h.s * sd, h.s * cd - h.c * sd};
}

// The twist nearest `wanted` for which within(twist) holds, outward in steps
// both ways (upward first on a tie), then halving the step between the last
// twist outside and the first inside; nullopt when no step is inside.
template <class Within>
std::optional<HalfTurn> nearest_within(const HalfTurn& wanted, const Within& within) {
  const auto edge = [&](HalfTurn inside, HalfTurn outside) {
    for (int halving = 0; halving < kHalvings; ++halving) {
      const double c = inside.c + outside.c, s = inside.s + outside.s;
      const double norm = 1.0 / std::sqrt(c * c + s * s);
      const HalfTurn middle{c * norm, s * norm};
      (within(middle) ? inside : outside) = middle;
    }
    return inside;
  };
  HalfTurn up = wanted, down = wanted;
  for (int k = 1; k <= kStepsEachWay; ++k) {
    const HalfTurn up_was = up, down_was = down;
    up = step(up, true);
    down = step(down, false);
    if (within(up)) return edge(up, up_was);
    if (within(down)) return edge(down, down_was);
  }
  return std::nullopt;
}

// Where no twist is within the limits: of the twists going least past them
// locally (excess(twist) sampled every 20 degrees from `from`, each sample no
// greater than the one before and less than the one after narrowed by
// thirds), the one whose clamped leg misses its target least. The least
// excess of all is tried first, and kept when it misses by no more than
// kNearEnough. try_twist(twist) makes a twist's clamped leg and returns how
// far it misses; keep() is called right after a try whose leg is the best so
// far (the caller keeps that leg). Returns the twist kept.
template <class Excess, class Try, class Keep>
HalfTurn nearest_ankle(const HalfTurn& from, const Excess& excess, const Try& try_twist,
                       const Keep& keep) {
  const auto two_steps = [](const HalfTurn& h, bool upward) {
    return step(step(h, upward), upward);
  };
  const auto between = [](const HalfTurn& a, const HalfTurn& b, double t) {
    const double c = a.c + t * (b.c - a.c), s = a.s + t * (b.s - a.s);
    const double norm = 1.0 / std::sqrt(c * c + s * s);
    return HalfTurn{c * norm, s * norm};
  };
  const auto narrowed = [&](const HalfTurn& around) {
    HalfTurn low = two_steps(around, false), high = two_steps(around, true);
    for (int third = 0; third < kExcessThirds; ++third) {
      const HalfTurn one = between(low, high, 1.0 / 3.0), two = between(low, high, 2.0 / 3.0);
      const double first = excess(one), second = excess(two);
      if (first < second - kExcessTie) {
        high = two;
      } else if (second < first - kExcessTie) {
        low = one;
      } else {
        low = one, high = two;
      }
    }
    return between(low, high, 0.5);
  };
  std::array<HalfTurn, kExcessSamples> sampled{};
  std::array<double, kExcessSamples> excesses{};
  std::size_t least = 0;
  for (std::size_t k = 0; k < kExcessSamples; ++k) {
    sampled[k] = k == 0 ? from : two_steps(sampled[k - 1], true);
    excesses[k] = excess(sampled[k]);
    if (excesses[k] < excesses[least] - kExcessTie) least = k;
  }
  HalfTurn kept = narrowed(sampled[least]);
  double nearest = try_twist(kept);
  keep();
  for (std::size_t k = 0; k < kExcessSamples && nearest > kNearEnough; ++k) {
    const double before = excesses[(k + kExcessSamples - 1) % kExcessSamples],
                 after = excesses[(k + 1) % kExcessSamples];
    if (k == least || !(excesses[k] <= before && excesses[k] < after)) continue;
    const HalfTurn twist = narrowed(sampled[k]);
    if (const double miss = try_twist(twist); miss < nearest - kMissTie) {
      nearest = miss, kept = twist;
      keep();
    }
  }
  return kept;
}

}  // namespace dancevo::grounding::twist_search
