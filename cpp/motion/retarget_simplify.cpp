#include "motion/retarget_simplify.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "motion/retarget_math.hpp"

namespace dancevo::motion {

namespace {

// The rotation of Euler angles (X, Y, Z) applied in `order` (Blender's modes).
rotation::Mat3 euler_matrix(const double* angles, const std::array<std::size_t, 3>& order) {
  Quaternion q{1.0, 0.0, 0.0, 0.0};
  for (const std::size_t axis : order)
    q = rotation::multiply(rotation::axis_angle(axis, angles[axis]), q);
  return rotation::to_matrix(q);
}

// The angle of the rotation between two rotation matrices.
double angle_between(const rotation::Mat3& a, const rotation::Mat3& b) {
  double trace = 0.0;  // trace(a^T b)
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k) trace += a[k * 3 + i] * b[k * 3 + i];
  return std::acos(std::clamp(0.5 * (trace - 1.0), -1.0, 1.0));
}

}  // namespace

double key_error(std::span<const double> samples, std::size_t width, KeyMeasure measure,
                 std::size_t a, std::size_t b, std::size_t s) {
  const KeyError error = measure.error;
  const double t = static_cast<double>(s - a) / static_cast<double>(b - a);
  const double* va = samples.data() + a * width;
  const double* vb = samples.data() + b * width;
  const double* vs = samples.data() + s * width;
  if (error == KeyError::euler_angle) {
    double lerp[3];
    for (std::size_t c = 0; c < 3; ++c) lerp[c] = va[c] + t * (vb[c] - va[c]);
    return angle_between(euler_matrix(lerp, measure.order), euler_matrix(vs, measure.order));
  }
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
      const double e = key_error(samples, width, measure, a, b, s);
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
