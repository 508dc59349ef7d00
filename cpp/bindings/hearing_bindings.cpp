// Hearing: a song in, the network's inputs out, as one call with the GIL
// released while the file is decoded and analysed.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings/module_parts.hpp"
#include "song/song.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

// A view of one of the song's float buffers that keeps the song alive.
py::array_t<float> view(const std::vector<float>& values, const InputMatrix& inputs,
                        py::handle owner) {
  const auto steps = static_cast<py::ssize_t>(inputs.steps());
  const auto channels = static_cast<py::ssize_t>(inputs.channels());
  if (values.empty()) return py::array_t<float>(std::vector<py::ssize_t>{0, channels});
  auto array = py::array_t<float>({steps, channels}, values.data(), owner);
  // read-only: the song's inputs are what every dancer hears
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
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

  py::class_<song::Heard>(m, "Song", "A song as the dancers hear it (see listen).")
      .def_property_readonly(
          "inputs",
          [](py::object self) {
            const auto& heard = self.cast<const song::Heard&>();
            return view(heard.inputs.values, heard.inputs, self);
          },
          "float32 array (steps, 16) for audio or (steps, 4) for MIDI, in [0, 1]; read-only.")
      .def_property_readonly("energy",
                             [](py::object self) {
                               const auto& h = self.cast<const song::Heard&>();
                               return view(h.traces.energy, h.inputs, self);
                             })
      .def_property_readonly("ratio",
                             [](py::object self) {
                               const auto& h = self.cast<const song::Heard&>();
                               return view(h.traces.ratio, h.inputs, self);
                             })
      .def_property_readonly("sigmoid",
                             [](py::object self) {
                               const auto& h = self.cast<const song::Heard&>();
                               return view(h.traces.sigmoid, h.inputs, self);
                             })
      .def_property_readonly(
          "kind",
          [](const song::Heard& h) { return h.inputs.kind == InputKind::audio ? "audio" : "midi"; })
      .def_property_readonly("step_seconds",
                             [](const song::Heard& h) { return h.inputs.step_seconds; })
      .def_property_readonly("steps", [](const song::Heard& h) { return h.inputs.steps(); })
      .def_property_readonly("seconds", [](const song::Heard& h) { return h.inputs.seconds(); })
      .def_property_readonly("names", [](const song::Heard& h) { return h.inputs.names; })
      .def_property_readonly("description", [](const song::Heard& h) { return h.description; })
      .def_property_readonly(
          "beats",
          [](py::object self) {
            const auto& heard = self.cast<const song::Heard&>();
            py::array_t<double> beats(static_cast<py::ssize_t>(heard.rhythm.beats.size()));
            std::copy(heard.rhythm.beats.begin(), heard.rhythm.beats.end(), beats.mutable_data());
            return beats;
          },
          "float64 beat times in seconds (tracked for audio, the quarter notes for MIDI).")
      .def_property_readonly(
          "beat_source",
          [](const song::Heard& h) {
            switch (h.rhythm.beat_source) {
              case BeatSource::tracked:
                return "tracked";
              case BeatSource::midi_grid:
                return "midi";
              case BeatSource::none:
                break;
            }
            return "none";
          },
          "Where the beats come from: 'tracked', 'midi' or 'none'.")
      .def_property_readonly(
          "levels",
          [](const song::Heard& h) {
            py::array_t<float> levels(static_cast<py::ssize_t>(h.rhythm.level_db.size()));
            std::copy(h.rhythm.level_db.begin(), h.rhythm.level_db.end(), levels.mutable_data());
            return levels;
          },
          "float32 loudness of every step's window in dB (10 log10 of the mean square), "
          "(steps,).");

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
        py::gil_scoped_release release;
        return song::listen(path, options);
      },
      py::arg("path"), py::arg("hearing") = audio::musical_preset(),
      py::arg("progress") = py::none(), py::arg("traces") = false,
      R"doc(Hear a song: an audio file (WAV, FLAC, OGG/Vorbis, MP3) or a MIDI file.

Returns a Song: .inputs, a read-only float32 array of shape (steps, 16) for
audio or (steps, 4) for MIDI, values in [0, 1], one row per .step_seconds
(1024/44100 s); .names (one per column), .kind ('audio' or 'midi'),
.description; with traces=True (audio only) .energy, .ratio and .sigmoid,
each of the same shape (the paper's Figure 2).

progress, if given, is called with the fraction done in [0, 1] and returns
True to go on or False to cancel (RuntimeError 'cancelled').
Raises InputError (a ValueError with .file and .problem) for a bad song.)doc");
}

}  // namespace dancevo::bindings
