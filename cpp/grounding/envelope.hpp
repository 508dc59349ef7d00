#pragma once
// Smoothing a root path so that its velocity never jumps (GROUNDING.md,
// "No pops"): sequences are per frame, accelerations per frame squared.
#include <cstddef>
#include <span>

namespace dancevo::grounding {

// How far a path may bend per frame squared: its second differences lie in
// [-down, up] (the root falls at most as fast as `down` lets it, and is
// caught or pushed up at most as hard as `up`).
struct Bend {
  double down = 0.0, up = 0.0;
};

// The root's height: a sequence z >= g (never below what keeps the body out of
// the floor) whose second differences all lie in [-bend.down, bend.up], equal
// to g wherever g itself bends within that. A look-ahead follower run forward
// and backward, their maximum, then the least cover bending up by at most
// bend.up (GROUNDING.md, "Up and down"). `out` has g's size;
// std::invalid_argument otherwise or for a bound < 0.
void bounded_bend_above(std::span<const double> g, Bend bend, std::span<double> out);
// The mirror: z <= g, every second difference in [-bend.down, bend.up] (the
// same done on -g, whose bends are the other way round).
void bounded_bend_below(std::span<const double> g, Bend bend, std::span<double> out);

// Velocities (frames x dims, row-major) whose change from one frame to the
// next is at most `a` in length: the forward and the backward rate limiter,
// averaged, so the result lags neither way and equals v wherever v changes by
// less than `a` on both sides.
void limit_changes(std::span<const double> v, std::size_t dims, double a, std::span<double> out);

}  // namespace dancevo::grounding
