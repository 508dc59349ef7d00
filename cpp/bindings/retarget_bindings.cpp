// Baking onto other rigs: bone maps (parse, presets, write back) and the
// rest-relative retargeting of a whole dance in one call, GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings/module_parts.hpp"
#include "motion/bone_map.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "motion/retarget.hpp"
#include "motion/retarget_math.hpp"
#include "motion/retarget_simplify.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<int, py::array::c_style | py::array::forcecast>;

// The map checked by the core, given back as the JSON text it writes (the add-on
// keeps a dict; every check lives here).
std::string normalised_bone_map(const std::string& text, const std::string& source) {
  return motion::bone_map_to_json(motion::parse_bone_map(text, source, motion::humanoid_34()));
}

py::array_t<double> retarget(const std::string& map_json, const std::string& source,
                             Doubles degrees, Doubles rests, Ints ancestors,
                             double facing_degrees) {
  const auto map = motion::parse_bone_map(map_json, source, motion::humanoid_34());
  const auto bones = static_cast<py::ssize_t>(map.target_bones().size());
  if (degrees.ndim() != 2 || degrees.shape(1) != static_cast<py::ssize_t>(motion::kChannelCount))
    throw py::value_error(source + ": degrees must have shape (frames, " +
                          std::to_string(motion::kChannelCount) + ")");
  if (rests.ndim() != 3 || rests.shape(0) != bones || rests.shape(1) != 3 || rests.shape(2) != 3)
    throw py::value_error(source + ": rests must have shape (" + std::to_string(bones) +
                          ", 3, 3), one per target bone");
  if (ancestors.ndim() != 1 || ancestors.shape(0) != bones)
    throw py::value_error(source + ": ancestors must have shape (" + std::to_string(bones) + ",)");
  std::vector<motion::TargetRest> targets(static_cast<std::size_t>(bones));
  for (py::ssize_t t = 0; t < bones; ++t) {
    for (py::ssize_t i = 0; i < 9; ++i)
      targets[static_cast<std::size_t>(t)].rotation[static_cast<std::size_t>(i)] =
          rests.data()[t * 9 + i];
    targets[static_cast<std::size_t>(t)].ancestor = ancestors.data()[t];
  }
  const motion::Retargeter retargeter(motion::humanoid_34(), map, targets, source, facing_degrees);
  const py::ssize_t frames = degrees.shape(0);
  py::array_t<double> out({frames, bones, py::ssize_t{4}});
  std::span<const double> in(degrees.data(), static_cast<std::size_t>(degrees.size()));
  std::span<double> target(out.mutable_data(), static_cast<std::size_t>(out.size()));
  {
    py::gil_scoped_release release;
    retargeter.retarget(in, target);
  }
  return out;
}

py::array_t<double> to_mode(Doubles quaternions, const std::string& mode) {
  if (quaternions.ndim() != 2 || quaternions.shape(1) != 4)
    throw py::value_error("quaternions must have shape (frames, 4)");
  std::size_t width = 0;
  try {
    width = motion::rotation_value_count(mode);
  } catch (const std::invalid_argument& error) {
    throw py::value_error(error.what());
  }
  py::array_t<double> out({quaternions.shape(0), static_cast<py::ssize_t>(width)});
  std::span<const double> in(quaternions.data(), static_cast<std::size_t>(quaternions.size()));
  std::span<double> target(out.mutable_data(), static_cast<std::size_t>(out.size()));
  py::gil_scoped_release release;
  motion::quaternions_to_mode(in, mode, target);
  return out;
}

py::array_t<long long> simplify(Doubles samples, bool quaternion, double tolerance,
                                const std::string& order) {
  if (samples.ndim() != 2 || samples.shape(0) < 1)
    throw py::value_error("samples must have shape (frames >= 1, width)");
  if (!(tolerance >= 0.0)) throw py::value_error("the error bound must be >= 0");
  if (quaternion && samples.shape(1) != 4)
    throw py::value_error("quaternion samples must have shape (frames, 4)");
  motion::KeyMeasure measure{
      quaternion ? motion::KeyError::quaternion_angle : motion::KeyError::component, {0, 1, 2}};
  if (!quaternion && !order.empty()) {
    if (!motion::rotation::parse_order(order, measure.order))
      throw py::value_error("unknown Euler order '" + order + "' (a permutation of XYZ)");
    if (samples.shape(1) != 3) throw py::value_error("Euler samples must have shape (frames, 3)");
    measure.error = motion::KeyError::euler_angle;
  }
  std::span<const double> in(samples.data(), static_cast<std::size_t>(samples.size()));
  std::vector<std::size_t> kept;
  {
    py::gil_scoped_release release;
    kept =
        motion::simplify_keys(in, static_cast<std::size_t>(samples.shape(1)), measure, tolerance);
  }
  py::array_t<long long> out(static_cast<py::ssize_t>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
    out.mutable_data()[i] = static_cast<long long>(kept[i]);
  return out;
}

}  // namespace

void bind_retarget(py::module_& m) {
  m.def(
      "bone_map_preset_names",
      [] {
        std::vector<std::string> names;
        for (const auto name : motion::bone_map_preset_names()) names.emplace_back(name);
        return names;
      },
      "Names of the built-in bone maps: dancer, rigify-metarig, rigify, mixamo.");
  m.def(
      "bone_map_preset_json",
      [](const std::string& name) { return std::string(motion::bone_map_preset_json(name)); },
      py::arg("name"), "A built-in bone map's JSON text (InputError for an unknown name).");
  m.def("check_bone_map", &normalised_bone_map, py::arg("text"), py::arg("source") = "<memory>",
        R"doc(Checks a "dancevo-bone-map" document against the body's CHANNEL_COUNT channels.

Returns the map as the core writes it (every row in channel order), or raises
InputError naming `source` and the place of the problem.)doc");
  m.def(
      "bone_map_target_bones",
      [](const std::string& text, const std::string& source) {
        return motion::parse_bone_map(text, source, motion::humanoid_34()).target_bones();
      },
      py::arg("text"), py::arg("source") = "<memory>",
      "The target bones a map drives, each once, in the order retarget() wants their rests.");
  m.def("retarget", &retarget, py::arg("bone_map_json"), py::arg("source"), py::arg("degrees"),
        py::arg("rests"), py::arg("ancestors"), py::arg("facing_degrees") = 0.0,
        R"doc(The dancer's angles as local rotations of the target rig's bones.

degrees: float64 (frames, CHANNEL_COUNT), the dancer's pose-bone Euler angles (degrees).
rests: float64 (bones, 3, 3), each target bone's rest rotation in world space
(columns: the bone's X, Y, Z axes), bones in bone_map_target_bones order.
ancestors: int (bones,), index of each bone's nearest mapped ancestor, or -1.
facing_degrees: the way the target faces, counter-clockwise about +Z from -Y
(90: +X); the dance turns with it.
Returns float64 (frames, bones, 4) quaternions (w, x, y, z), the pose bones'
rotation_quaternion, sign-continuous over frames. GIL released.)doc");
  m.def("quaternions_to_mode", &to_mode, py::arg("quaternions"), py::arg("mode"),
        R"doc(One bone's quaternions (frames, 4) as a pose bone of rotation_mode `mode` keys
them: (frames, 4) for QUATERNION and AXIS_ANGLE (angle, x, y, z), (frames, 3) radians
X, Y, Z for an Euler order, continuous over frames. GIL released.)doc");
  m.def("simplify_keys", &simplify, py::arg("samples"), py::arg("quaternion"), py::arg("tolerance"),
        py::arg("order") = "",
        R"doc(Frame indices (int64, increasing, first and last included) to key so that
LINEAR interpolation stays within `tolerance` of every frame of samples
(frames, width), in radians: with quaternion=True (width 4) the rotation angle;
with an Euler `order` ("XYZ", "YXZ", ...; width 3) the angle of the rotation
between the interpolated angles and the true ones; else the largest component
difference. GIL released.)doc");
}

}  // namespace dancevo::bindings
