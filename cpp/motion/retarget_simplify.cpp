#include "motion/retarget_simplify.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "motion/retarget_math.hpp"

namespace dancevo::motion {

namespace {

// The rotation of Euler angles (X, Y, Z) applied in `order` (Blender's modes).
Quaternion euler_quaternion(const double* angles, const std::array<std::size_t, 3>& order) {
  Quaternion q{1.0, 0.0, 0.0, 0.0};
  for (const std::size_t axis : order)
    q = rotation::multiply(rotation::axis_angle(axis, angles[axis]), q);
  return q;
}

// The angle of the rotation between two unit quaternions (either sign).
double angle_between(const Quaternion& a, const Quaternion& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return 2.0 * std::acos(std::min(1.0, std::abs(dot)));
}

// The rotation between the Euler angles interpolated from frame a to frame b
// and the true rotation at s (`truth`, the sample's own rotation).
double euler_error(const double* va, const double* vb, double t, const Quaternion& truth,
                   const std::array<std::size_t, 3>& order) {
  double lerp[3];
  for (std::size_t c = 0; c < 3; ++c) lerp[c] = va[c] + t * (vb[c] - va[c]);
  return angle_between(euler_quaternion(lerp, order), truth);
}

}  // namespace

double key_error(std::span<const double> samples, std::size_t width, KeyMeasure measure,
                 std::size_t a, std::size_t b, std::size_t s) {
  const KeyError error = measure.error;
  const double t = static_cast<double>(s - a) / static_cast<double>(b - a);
  const double* va = samples.data() + a * width;
  const double* vb = samples.data() + b * width;
  const double* vs = samples.data() + s * width;
  if (error == KeyError::euler_angle)
    return euler_error(va, vb, t, euler_quaternion(vs, measure.order), measure.order);
  if (error == KeyError::component) {
    double worst = 0.0;
    for (std::size_t c = 0; c < width; ++c)
      worst = std::max(worst, std::abs(va[c] + t * (vb[c] - va[c]) - vs[c]));
    return worst;
  }
  // Blender interpolates each quaternion component, then normalises.
  double lerp[4], norm = 0.0, dot = 0.0, sample_norm = 0.0;
  for (std::size_t c = 0; c < 4; ++c) {
    lerp[c] = va[c] + t * (vb[c] - va[c]);
    norm += lerp[c] * lerp[c];
    sample_norm += vs[c] * vs[c];
  }
  if (norm < 1e-24) return 3.141592653589793;
  for (std::size_t c = 0; c < 4; ++c) dot += lerp[c] * vs[c];
  const double cosine = std::min(1.0, std::abs(dot) / std::sqrt(norm * sample_norm));
  return 2.0 * std::acos(cosine);
}

std::vector<std::size_t> simplify_keys(std::span<const double> samples, std::size_t width,
                                       KeyMeasure measure, double tolerance) {
  if (width == 0 || samples.size() % width != 0)
    throw std::invalid_argument("simplify_keys: samples must be frames x width");
  if (measure.error == KeyError::quaternion_angle && width != 4)
    throw std::invalid_argument("simplify_keys: quaternion samples have width 4");
  if (measure.error == KeyError::euler_angle && width != 3)
    throw std::invalid_argument("simplify_keys: Euler samples have width 3");
  if (!(tolerance >= 0.0)) throw std::invalid_argument("simplify_keys: tolerance must be >= 0");
  const std::size_t frames = samples.size() / width;
  if (frames <= 2) {
    std::vector<std::size_t> all(frames);
    for (std::size_t f = 0; f < frames; ++f) all[f] = f;
    return all;
  }
  // Euler samples: each frame's true rotation once, not once per span it falls in.
  std::vector<Quaternion> truth;
  if (measure.error == KeyError::euler_angle) {
    truth.reserve(frames);
    for (std::size_t f = 0; f < frames; ++f)
      truth.push_back(euler_quaternion(samples.data() + f * 3, measure.order));
  }
  const auto error_at = [&](std::size_t a, std::size_t b, std::size_t s) {
    if (truth.empty()) return key_error(samples, width, measure, a, b, s);
    const double t = static_cast<double>(s - a) / static_cast<double>(b - a);
    return euler_error(samples.data() + a * 3, samples.data() + b * 3, t, truth[s], measure.order);
  };
  std::vector<bool> keep(frames, false);
  keep.front() = keep.back() = true;
  // Split each span at its worst frame until every dropped frame is within the
  // bound; a stack instead of recursion, since a song has 10,000 frames.
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, frames - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t s = a + 1; s < b; ++s) {
      const double e = error_at(a, b, s);
      if (e > worst) worst = e, at = s;
    }
    if (at == a || worst <= tolerance) continue;
    keep[at] = true;
    spans.emplace_back(a, at);
    spans.emplace_back(at, b);
  }
  std::vector<std::size_t> kept;
  for (std::size_t f = 0; f < frames; ++f)
    if (keep[f]) kept.push_back(f);
  return kept;
}

}  // namespace dancevo::motion
