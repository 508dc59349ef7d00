#pragma once
// Every bone's keys of a bake in one call: the retargeted quaternions of all
// bones turned into each pose bone's own rotation mode, and, with an error
// bound, only the frames that linear interpolation needs (retarget_simplify).
// One call over contiguous arrays, so the add-on crosses into the core once per
// bake rather than twice per bone, and the bones spread over the cores.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace dancevo::motion {

// One bone's keys: the frame indices (into the dance's frames) and, for each,
// the `width` values of its rotation channels (row-major).
struct BoneKeys {
  std::vector<std::size_t> frames;
  std::vector<double> values;
  std::size_t width = 0;
};

// quaternions: frames x bones x 4 (w, x, y, z), as retarget() gives them.
// modes: each bone's rotation mode ("QUATERNION", "AXIS_ANGLE" or an Euler
// order such as "XYZ"). allowed: the frame indices that may be keyed,
// increasing (every frame, or every k-th and the last). tolerance: radians, the
// bound on each bone's rotation between kept keys (0: every allowed frame is
// kept); Euler bones are bounded on the rotation their three angles make in
// the bone's order. Throws std::invalid_argument for an unknown mode, sizes
// that do not fit, or a frame outside the dance.
std::vector<BoneKeys> bake_keys(std::span<const double> quaternions, std::size_t frames,
                                std::span<const std::string> modes,
                                std::span<const std::size_t> allowed, double tolerance);

}  // namespace dancevo::motion
