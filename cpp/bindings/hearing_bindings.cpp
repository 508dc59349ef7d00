// Hearing: a song in, the network's inputs out, as one call with the GIL
// released while the file is decoded and analysed.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings/module_parts.hpp"
#include "bindings/numpy_views.hpp"
#include "song/song.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

py::dict heard_to_python(song::Heard&& heard) {
  const auto steps = static_cast<py::ssize_t>(heard.inputs.steps());
  const auto channels = static_cast<py::ssize_t>(heard.inputs.channels());
  py::dict result;
  result["kind"] = heard.inputs.kind == InputKind::audio ? "audio" : "midi";
  result["step_seconds"] = heard.inputs.step_seconds;
  result["names"] = heard.inputs.names;
  result["description"] = heard.description;
  result["inputs"] = to_numpy(std::move(heard.inputs.values), {steps, channels});
  if (!heard.traces.energy.empty()) {
    result["energy"] = to_numpy(std::move(heard.traces.energy), {steps, channels});
    result["ratio"] = to_numpy(std::move(heard.traces.ratio), {steps, channels});
    result["sigmoid"] = to_numpy(std::move(heard.traces.sigmoid), {steps, channels});
  }
  return result;
}

}  // namespace

void bind_hearing(py::module_& m) {
  using audio::HearingParams;
  py::enum_<audio::BandLayout>(m, "BandLayout")
      .value("paper", audio::BandLayout::paper)
      .value("log", audio::BandLayout::log);
  py::enum_<audio::Window>(m, "Window")
      .value("rectangular", audio::Window::rectangular)
      .value("hann", audio::Window::hann);
  py::enum_<audio::Novelty>(m, "Novelty")
      .value("energy_ratio", audio::Novelty::energy_ratio)
      .value("log_flux", audio::Novelty::log_flux);

  py::class_<HearingParams>(m, "HearingParams",
                            "How a song becomes the 16 audio inputs (cpp/audio/PULSES.md).")
      .def(py::init<>())
      .def_readwrite("preset", &HearingParams::preset)
      .def_readwrite("bands", &HearingParams::bands)
      .def_readwrite("window", &HearingParams::window)
      .def_readwrite("novelty", &HearingParams::novelty)
      .def_readwrite("alpha", &HearingParams::alpha)
      .def_readwrite("beta", &HearingParams::beta)
      .def_readwrite("gamma", &HearingParams::gamma)
      .def_readwrite("history", &HearingParams::history)
      .def_readwrite("quiet_below_db", &HearingParams::quiet_below_db)
      .def(
          "validate", [](const HearingParams& p) { audio::validate(p); },
          "Raises ValueError naming the first field out of range.");
  m.def("hearing_preset", &audio::preset_by_name, py::arg("name"),
        "The parameters of a preset: 'paper' or 'musical'.");

  m.def(
      "listen",
      [](const std::filesystem::path& path, const HearingParams& hearing, py::object progress,
         bool traces) {
        song::ListenOptions options;
        options.hearing = hearing;
        options.keep_traces = traces;
        if (!progress.is_none()) {
          // Called from the analysis with the GIL released: take it back briefly.
          options.progress = [progress](double done) {
            py::gil_scoped_acquire gil;
            return progress(done).cast<bool>();
          };
        }
        song::Heard heard;
        {
          py::gil_scoped_release release;
          heard = song::listen(path, options);
        }
        return heard_to_python(std::move(heard));
      },
      py::arg("path"), py::arg("hearing") = audio::musical_preset(),
      py::arg("progress") = py::none(), py::arg("traces") = false,
      R"doc(Hear a song: an audio file (WAV, FLAC, OGG/Vorbis, MP3) or a MIDI file.

Returns a dict: 'inputs' float32 array of shape (steps, 16) for audio or
(steps, 4) for MIDI, values in [0, 1]; 'step_seconds' (1024/44100);
'names' (one per column); 'kind' ('audio' or 'midi'); 'description'; and
with traces=True (audio only) 'energy', 'ratio' and 'sigmoid', each of the
same shape as 'inputs' (the paper's Figure 2).

progress, if given, is called with the fraction done in [0, 1] and returns
True to go on or False to cancel (RuntimeError 'cancelled').
Raises InputError (a ValueError with .file and .problem) for a bad song.)doc");
}

}  // namespace dancevo::bindings
