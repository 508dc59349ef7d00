#pragma once
// Smoothing a root path so that its velocity never jumps (GROUNDING.md,
// "No pops"): sequences are per frame, accelerations per frame squared.
#include <cstddef>
#include <span>

namespace dancevo::grounding {

// The root's height: a sequence z >= g (never below what keeps the body out of
// the floor) whose second differences all lie in [-a, a], equal to g wherever
// g itself bends by less than that. A look-ahead follower run forward and
// backward, their maximum, then the least cover bending by at most a
// (GROUNDING.md, "Up and down"). `out` has g's size; std::invalid_argument
// otherwise or for a < 0.
void bounded_bend_above(std::span<const double> g, double a, std::span<double> out);
// The mirror: z <= g, every second difference in [-a, a] (the same done on -g).
void bounded_bend_below(std::span<const double> g, double a, std::span<double> out);

// Velocities (frames x dims, row-major) whose change from one frame to the
// next is at most `a` in length: the forward and the backward rate limiter,
// averaged, so the result lags neither way and equals v wherever v changes by
// less than `a` on both sides.
void limit_changes(std::span<const double> v, std::size_t dims, double a, std::span<double> out);

}  // namespace dancevo::grounding
