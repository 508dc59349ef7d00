// Grounding: root motion that puts a dance on the floor, for the five dancers
// (their body mesh handed over once) and for any armature a dance is baked onto
// (its rest bones), one call per dance or per generation with the GIL
// released; and the floor figures the check measures with.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings/module_parts.hpp"
#include "common/errors.hpp"
#include "grounding/ground_figures.hpp"
#include "grounding/grounder.hpp"
#include "motion/bone_map.hpp"
#include "motion/bone_map_presets.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<int, py::array::c_style | py::array::forcecast>;

void require_shape(const Doubles& array, std::vector<py::ssize_t> shape, const std::string& what) {
  bool ok = array.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t d = 0; ok && d < shape.size(); ++d)
    ok = shape[d] < 0 || array.shape(static_cast<py::ssize_t>(d)) == shape[d];
  if (ok) return;
  std::string wanted;
  for (const py::ssize_t size : shape) {
    if (!wanted.empty()) wanted += ", ";
    wanted += size < 0 ? std::string("n") : std::to_string(size);
  }
  if (shape.size() == 1) wanted += ",";
  throw py::value_error(what + " must have shape (" + wanted + ")");
}

// Points (n, 3) on bones named by `bones` (n names) of `skeleton`.
std::vector<grounding::BodyPoint> body_points(const grounding::RestSkeleton& skeleton,
                                              const std::optional<Doubles>& points,
                                              const std::vector<std::string>& bones,
                                              const std::string& source) {
  std::vector<grounding::BodyPoint> result;
  if (!points) return result;
  require_shape(*points, {-1, 3}, "points");
  if (static_cast<py::ssize_t>(bones.size()) != points->shape(0))
    throw py::value_error("point_bones must name one bone per point");
  const double* xyz = points->data();
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const auto bone = skeleton.index(bones[i]);
    if (!bone)
      throw InputError(source, "a point of the body is on \"" + bones[i] +
                                   "\", which is not a bone of the skeleton");
    result.push_back({*bone, {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}});
  }
  return result;
}

// (planted dance, locations): the same shape as `degrees` and its frames x 3.
py::tuple ground(const grounding::Grounder& grounder, Doubles degrees, double fps) {
  if (degrees.ndim() == 2) {
    require_shape(degrees, {-1, 34}, "degrees");
    py::array_t<double> planted({degrees.shape(0), py::ssize_t{34}});
    py::array_t<double> out({degrees.shape(0), py::ssize_t{3}});
    std::span<const double> in(degrees.data(), static_cast<std::size_t>(degrees.size()));
    std::span<double> angles(planted.mutable_data(), static_cast<std::size_t>(planted.size()));
    std::span<double> location(out.mutable_data(), static_cast<std::size_t>(out.size()));
    {
      py::gil_scoped_release release;
      grounder.ground_into(in, fps, angles, location);
    }
    return py::make_tuple(planted, out);
  }
  require_shape(degrees, {-1, -1, 34}, "degrees");
  const py::ssize_t dances = degrees.shape(0), frames = degrees.shape(1);
  py::array_t<double> planted({dances, frames, py::ssize_t{34}});
  py::array_t<double> out({dances, frames, py::ssize_t{3}});
  std::vector<std::span<const double>> spans;
  for (py::ssize_t d = 0; d < dances; ++d)
    spans.emplace_back(degrees.data() + d * frames * 34, static_cast<std::size_t>(frames * 34));
  std::span<double> angles(planted.mutable_data(), static_cast<std::size_t>(planted.size()));
  std::span<double> locations(out.mutable_data(), static_cast<std::size_t>(out.size()));
  {
    py::gil_scoped_release release;
    grounding::ground_all_into(grounder, spans, fps, angles, locations);
  }
  return py::make_tuple(planted, out);
}

py::dict root_motion_of(const std::string& text, const std::string& source) {
  const auto map = motion::parse_bone_map(text, source, motion::humanoid_34());
  const auto soles = [](const std::vector<motion::SoleBone>& sole) {
    py::list list;
    for (const auto& bone : sole) list.append(py::make_tuple(bone.bone, bone.follows));
    return list;
  };
  py::dict root;
  root["bone"] = map.root_motion.bone;
  root["left_foot"] = soles(map.root_motion.left_foot);
  root["right_foot"] = soles(map.root_motion.right_foot);
  return root;
}

py::dict figures_dict(const grounding::FloorFigures& f) {
  py::dict d;
  d["frames"] = f.frames;
  d["on_floor"] = f.on_floor;
  d["median_height"] = f.median_height;
  d["deepest"] = f.deepest;
  d["highest"] = f.highest;
  d["median_slide"] = f.median_slide;
  d["slide_samples"] = f.slide_samples;
  d["largest_root_step"] = f.largest_root_step;
  d["largest_speed_change"] = f.largest_speed_change;
  d["largest_point_speed_change"] = f.largest_point_speed_change;
  d["snapping"] = f.snapping;
  return d;
}

}  // namespace

void bind_grounding(py::module_& m) {
  m.attr("SNAP_SPEED_CHANGE") = grounding::kSnapSpeedChange;
  py::class_<grounding::Grounder>(m, "Grounder",
                                  R"doc(Root motion that puts a rig's dances on the floor.

Made once per rig (for_dancers, for_rig); ground() then takes any dance of it.
The method: cpp/grounding/GROUNDING.md.)doc")
      .def_static(
          "for_dancers",
          [](Doubles points, const std::vector<std::string>& point_bones, double floor) {
            const auto& body = motion::humanoid_34();
            auto skeleton = grounding::dancer_skeleton(body);
            auto surface = body_points(skeleton, points, point_bones, "<the dancers' body>");
            return grounding::Grounder(
                body,
                motion::parse_bone_map(motion::bone_map_preset_json("dancer"), "dancer", body),
                std::move(skeleton), std::move(surface), floor, "<the dancers' body>");
          },
          py::arg("points"), py::arg("point_bones"), py::arg("floor") = 0.0,
          R"doc(The five dancers: their rig from the channel map, their body mesh at rest.

points: float64 (n, 3), the body mesh's vertices in the rig's rest space (metres);
point_bones: the bone each vertex moves with; floor: the floor's height there.)doc")
      .def_static(
          "for_rig",
          [](const std::string& map_json, const std::string& source,
             const std::vector<std::string>& names, Ints parents, Doubles heads, Doubles tails,
             Doubles rests, double scale, double facing_degrees) {
            const auto bones = static_cast<py::ssize_t>(names.size());
            if (parents.ndim() != 1 || parents.shape(0) != bones)
              throw py::value_error("parents must have shape (" + std::to_string(bones) + ",)");
            require_shape(heads, {bones, 3}, "heads");
            require_shape(tails, {bones, 3}, "tails");
            require_shape(rests, {bones, 3, 3}, "rests");
            grounding::RestSkeleton skeleton;
            skeleton.scale = scale;
            for (py::ssize_t b = 0; b < bones; ++b) {
              grounding::RestBone bone;
              bone.name = names[static_cast<std::size_t>(b)];
              bone.parent = parents.data()[b];
              for (std::size_t d = 0; d < 3; ++d) {
                bone.head[d] = heads.data()[b * 3 + static_cast<py::ssize_t>(d)];
                bone.tail[d] = tails.data()[b * 3 + static_cast<py::ssize_t>(d)];
              }
              for (std::size_t i = 0; i < 9; ++i)
                bone.rotation[i] = rests.data()[b * 9 + static_cast<py::ssize_t>(i)];
              skeleton.bones.push_back(std::move(bone));
            }
            const auto map = motion::parse_bone_map(map_json, source, motion::humanoid_34());
            return grounding::Grounder(motion::humanoid_34(), map, std::move(skeleton), {},
                                       std::nullopt, source, facing_degrees);
          },
          py::arg("bone_map_json"), py::arg("source"), py::arg("names"), py::arg("parents"),
          py::arg("heads"), py::arg("tails"), py::arg("rests"), py::arg("scale") = 1.0,
          py::arg("facing_degrees") = 0.0,
          R"doc(An armature a dance is baked onto, through a bone map (version 2's root_motion).

names, parents (int, -1 for a root): every bone of the armature; heads, tails
float64 (bones, 3) and rests (bones, 3, 3) (columns X, Y, Z) at rest in the
world, as retarget() takes them; scale: the object's uniform scale. The soles
are the ends of the map's sole bones; the floor is their rest height.)doc")
      .def_property_readonly(
          "root_bone", [](const grounding::Grounder& g) { return g.body().root_bone(); },
          "The bone whose location the root motion keys.")
      .def_property_readonly(
          "floor", [](const grounding::Grounder& g) { return g.body().floor(); },
          "The floor's height (metres, world).")
      .def("ground", &ground, py::arg("degrees"), py::arg("fps"),
           R"doc((planted, location) for one dance (frames, 34) or several (dances,
frames, 34): the dance with its feet planted (the legs changed while a foot is
on the floor), the same shape, and the root bone's pose location at every
frame, float64 (frames, 3) or (dances, frames, 3), in its rest axes and the
armature's units. GIL released; dances spread over the cores.)doc");

  py::class_<grounding::FloorMeter>(m, "FloorMeter",
                                    "The floor figures of a body, measured frame by frame.")
      .def(py::init<double, double, double, double>(), py::arg("fps"), py::arg("floor"),
           py::arg("above"), py::arg("below"))
      .def(
          "add",
          [](grounding::FloorMeter& meter, Doubles points, std::optional<Doubles> root) {
            require_shape(points, {-1, 3}, "points");
            std::span<const double> at(points.data(), static_cast<std::size_t>(points.size()));
            std::span<const double> root_at;
            if (root) {
              require_shape(*root, {3}, "root");
              root_at = {root->data(), 3};
            }
            meter.add(at, root_at);
          },
          py::arg("points"), py::arg("root") = py::none(),
          "One frame: points (n, 3) in the world, the root's position (3,) or None.")
      .def(
          "figures",
          [](const grounding::FloorMeter& meter) { return figures_dict(meter.figures()); },
          R"doc({frames, on_floor (share of frames whose lowest point is within the band),
median_height, deepest, highest (metres), median_slide (m/s), slide_samples,
largest_root_step (m), largest_speed_change (m/s), largest_point_speed_change (m/s), snapping}.)doc");

  m.def("bone_map_root_motion", &root_motion_of, py::arg("text"), py::arg("source") = "<memory>",
        R"doc({bone, left_foot, right_foot} of a bone map: the root-motion bone and the sole
bones as (bone, follows) pairs (follows "" for the bone itself), the file's or the
default of BONE_MAPS.md.)doc");
}

}  // namespace dancevo::bindings
