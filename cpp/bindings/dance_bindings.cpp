// Dancing: the five dancers of a generation over a whole song in one call,
// with the GIL released, into one contiguous array the add-on keys from.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/module_parts.hpp"
#include "breeding/fits.hpp"
#include "dance/choreographer.hpp"
#include "formats/population_file.hpp"
#include "motion/body_parts.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/channel_map.hpp"
#include "song/song.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using Degrees = py::array_t<double, py::array::c_style | py::array::forcecast>;

constexpr auto kChannels = static_cast<py::ssize_t>(motion::kChannelCount);

// `out` when it has the right shape (re-breeding reuses it: no fresh pages),
// else a new array.
Degrees output_for(py::object out, py::ssize_t dancers, py::ssize_t frames) {
  if (!out.is_none()) {
    auto given = out.cast<py::array_t<double>>();
    if (given.ndim() == 3 && given.shape(0) == dancers && given.shape(1) == frames &&
        given.shape(2) == kChannels && (given.flags() & py::array::c_style) && given.writeable())
      return given;
  }
  return Degrees({dancers, frames, kChannels});
}

}  // namespace

void bind_dance(py::module_& m) {
  // The body's channel count (cpp/motion/channel_map.hpp), the last axis of every dance array.
  m.attr("CHANNEL_COUNT") = motion::kChannelCount;
  m.def(
      "channel_map_json", [] { return std::string(motion::humanoid_34_json()); },
      "The built-in body (bones, axes, limits of its CHANNEL_COUNT channels) as JSON text.");
  m.def(
      "part_channels",
      [](const std::string& parts) { return motion::part_channels(motion::humanoid_34(), parts); },
      py::arg("parts"),
      "The channels (network outputs) of body parts such as \"arms,leg.L\" (head, torso, arm.L, "
      "arm.R, leg.L, leg.R, arms, legs, all), ascending; ValueError naming an unknown part.");
  m.def(
      "part_names",
      [](const std::vector<std::size_t>& channels) {
        return motion::part_names(motion::humanoid_34(), channels);
      },
      py::arg("channels"),
      "The parts whose channels these are, as part_channels reads them (\"arms\", \"all\"); "
      "\"\" when no part is whole.");

  py::class_<dance::Choreographer>(
      m, "Choreographer",
      "Turns dancers and a song into joint angles (keeps buffers between calls).")
      .def(py::init([] { return dance::Choreographer(motion::humanoid_34()); }))
      .def(
          "frames",
          [](const dance::Choreographer& c, const song::Heard& song, double fps) {
            return c.frames(song.inputs, fps);
          },
          py::arg("song"), py::arg("fps"),
          "Frames at fps covering the song: frame f is at time f/fps.")
      .def(
          "perform",
          [](dance::Choreographer& c, const formats::PopulationFile& population,
             const song::Heard& song, double fps, py::object out) {
            const auto frames = static_cast<py::ssize_t>(c.frames(song.inputs, fps));
            Degrees degrees = output_for(out, neat::kPopulationSize, frames);
            std::vector<neat::Genome> genomes;
            for (const auto& dancer : population.population.current().dancers)
              genomes.push_back(dancer.genome);
            std::span<double> target(degrees.mutable_data(),
                                     static_cast<std::size_t>(degrees.size()));
            {
              py::gil_scoped_release release;
              // As the population moves (files before the motion models: paper).
              c.perform_into(genomes, song.inputs, song.rhythm, population.motion, fps, target);
            }
            return degrees;
          },
          py::arg("population"), py::arg("song"), py::arg("fps"), py::arg("out") = py::none(),
          R"doc(The current generation's five dances over the whole song.

Returns float64 degrees of shape (5, frames, CHANNEL_COUNT): dancer, frame (frame f at
time f/fps), channel (in channel_map_json's order), danced with the population's
motion model (the musical one times the moves by the song's rhythm). Pass the
previous result as `out` to reuse its memory when the shape is unchanged. GIL
released.)doc")
      .def(
          "perform_dancer",
          [](dance::Choreographer& c, const std::string& dancer_json, const song::Heard& song,
             double fps) {
            // A dancer of the body that hears the song's kind (cpp/breeding's fits-check).
            const auto dancer = breeding::read_dancer({dancer_json, "<memory>"});
            breeding::check_fits(dancer, "<memory>",
                                 breeding::song_of_kind(song.inputs.kind, "the song"));
            const auto frames = static_cast<py::ssize_t>(c.frames(song.inputs, fps));
            Degrees degrees({frames, kChannels});
            std::span<double> target(degrees.mutable_data(),
                                     static_cast<std::size_t>(degrees.size()));
            py::gil_scoped_release release;
            c.perform_into(std::span(&dancer.genome, 1), song.inputs, song.rhythm, dancer.motion,
                           fps, target);
            return degrees;
          },
          py::arg("dancer_json"), py::arg("song"), py::arg("fps"),
          "One dancer file's dance, as its file says it moves: float64 degrees of shape\n"
          "(frames, CHANNEL_COUNT).");
}

}  // namespace dancevo::bindings
