// Pictures the core draws (cpp/figures): the paper's Figure 2 for a heard song
// and a stretch, text labels, and PNG encoding, as numpy RGBA arrays or bytes.
// Drawing runs with the GIL released; only the copy into numpy holds it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings/module_parts.hpp"
#include "figures/dance_figure.hpp"
#include "figures/figure2.hpp"
#include "figures/label.hpp"
#include "figures/picture.hpp"
#include "song/song.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using Rgba = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

Rgba to_numpy(const figures::Picture& picture) {
  Rgba array({py::ssize_t{picture.height}, py::ssize_t{picture.width}, py::ssize_t{4}});
  std::memcpy(array.mutable_data(), picture.rgba.data(), picture.rgba.size());
  return array;
}

figures::Picture from_numpy(const Rgba& array) {
  if (array.ndim() != 3 || array.shape(2) != 4 || array.shape(0) < 1 || array.shape(1) < 1)
    throw std::invalid_argument("a picture must be a uint8 array of shape (height, width, 4)");
  figures::Picture picture;
  picture.height = static_cast<int>(array.shape(0));
  picture.width = static_cast<int>(array.shape(1));
  picture.rgba.assign(array.data(), array.data() + array.size());
  return picture;
}

figures::Picture figure2_of(const song::Heard& song, std::optional<double> from,
                            std::optional<double> to, const audio::HearingParams& hearing,
                            const std::string& title) {
  if (song.inputs.kind == InputKind::audio && song.traces.energy.empty())
    throw std::invalid_argument(
        "the song was heard without Figure 2's traces: hear it with listen(..., traces=True)");
  const figures::Stretch stretch = figures::stretch_of(song.inputs, from, to);
  py::gil_scoped_release release;
  return figures::draw_figure2(song.inputs, song.traces, hearing.beta, stretch, title);
}

using Degrees = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The dances of several dancers (dancers, frames, channels) as Performances the
// figures read (copies: the drawing runs without the GIL).
std::vector<motion::Performance> performances_of(const Degrees& degrees, double fps) {
  if (degrees.ndim() != 3)
    throw std::invalid_argument("dances must be an array of shape (dancers, frames, channels)");
  std::vector<motion::Performance> performances(static_cast<std::size_t>(degrees.shape(0)));
  const auto frames = static_cast<std::size_t>(degrees.shape(1));
  const auto channels = static_cast<std::size_t>(degrees.shape(2));
  for (std::size_t d = 0; d < performances.size(); ++d) {
    auto& p = performances[d];
    p.frames = frames, p.channels = channels, p.fps = fps;
    const double* first = degrees.data() + d * frames * channels;
    p.degrees.assign(first, first + frames * channels);
  }
  return performances;
}

}  // namespace

void bind_figures(py::module_& m) {
  m.def(
      "dance_figure",
      [](const song::Heard& song, const Degrees& dances, double fps,
         const std::vector<std::string>& names, std::optional<double> from_seconds,
         std::optional<double> to_seconds, const std::string& title) {
        if (song.rhythm.steps() != song.inputs.steps())
          throw std::invalid_argument("the song was heard without its rhythm");
        const auto performances = performances_of(dances, fps);
        if (names.size() != performances.size())
          throw std::invalid_argument("give one name per dancer (" +
                                      std::to_string(performances.size()) + ")");
        std::vector<figures::DancerTrace> traces;
        for (std::size_t d = 0; d < performances.size(); ++d)
          traces.push_back({names[d], &performances[d]});
        const figures::Stretch stretch = figures::stretch_of(song.inputs, from_seconds, to_seconds);
        figures::Picture picture;
        {
          py::gil_scoped_release release;
          picture = figures::draw_dance_figure(song.rhythm, traces, stretch, title);
        }
        return to_numpy(picture);
      },
      py::arg("song"), py::arg("dances"), py::arg("fps"), py::arg("names"),
      py::arg("from_seconds") = py::none(), py::arg("to_seconds") = py::none(),
      py::arg("title") = "",
      R"doc(How dancers move with their song over a stretch: the song's loudness and
beats, then each dancer's joint speed (cpp/figures/dance_figure.hpp).

dances: float64 degrees (dancers, frames, channels) at fps, frame f at f/fps
over the whole song (as Choreographer.perform gives them); names: one per
dancer. Returns uint8 RGBA (height, width 1400, 4), rows top to bottom. Raises
ValueError for a stretch outside the song or dances of another length.)doc");
  m.def(
      "figure2",
      [](const song::Heard& song, std::optional<double> from_seconds,
         std::optional<double> to_seconds, const audio::HearingParams& hearing,
         const std::string& title) {
        return to_numpy(figure2_of(song, from_seconds, to_seconds, hearing, title));
      },
      py::arg("song"), py::arg("from_seconds") = py::none(), py::arg("to_seconds") = py::none(),
      py::arg("hearing") = audio::musical_preset(), py::arg("title") = "",
      R"doc(The paper's Figure 2 (energies, ratios, pulses of every input) for a stretch.

song: a Song heard with traces=True (a MIDI song draws its inputs only).
from_seconds/to_seconds: the stretch (default the whole song; an end past the
song's is cut). hearing: the hearing the song was heard with (its beta scales
the novelty row). Returns a uint8 array (height, width 1400, 4), RGBA, rows top
to bottom. Raises ValueError for a stretch outside the song or a song without
traces.)doc");
  m.def(
      "figure2_png",
      [](const song::Heard& song, std::optional<double> from_seconds,
         std::optional<double> to_seconds, const audio::HearingParams& hearing,
         const std::string& title) {
        const figures::Picture picture = figure2_of(song, from_seconds, to_seconds, hearing, title);
        std::string bytes;
        {
          py::gil_scoped_release release;
          bytes = figures::encode_png(picture);
        }
        return py::bytes(bytes);
      },
      py::arg("song"), py::arg("from_seconds") = py::none(), py::arg("to_seconds") = py::none(),
      py::arg("hearing") = audio::musical_preset(), py::arg("title") = "",
      "figure2(...) as PNG file bytes.");
  m.def(
      "draw_label",
      [](const std::string& text, int width, int height) {
        figures::Picture picture;
        {
          py::gil_scoped_release release;
          picture = figures::draw_label(text, width, height);
        }
        return to_numpy(picture);
      },
      py::arg("text"), py::arg("width"), py::arg("height"),
      "One line of white text on near-black: uint8 RGBA (height, width, 4), rows top to bottom.");
  m.def(
      "encode_png",
      [](const Rgba& rgba) {
        const figures::Picture picture = from_numpy(rgba);
        std::string bytes;
        {
          py::gil_scoped_release release;
          bytes = figures::encode_png(picture);
        }
        return py::bytes(bytes);
      },
      py::arg("rgba"),
      "PNG file bytes of a uint8 RGBA array (height, width, 4), rows top to bottom.");
}

}  // namespace dancevo::bindings
