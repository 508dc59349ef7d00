// The population of five, as the add-on breeds it: every call is quick
// (microseconds), so the GIL is kept, but a mutate that chooses its variants
// on the song (some 20 ms), which lets other threads run; files travel as JSON text, which the
// add-on stores in the .blend. A thin adapter over cpp/breeding, which the
// command line shares: the rules (what fits, how a population starts) live there.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings/module_parts.hpp"
#include "breeding/dancers.hpp"
#include "breeding/fits.hpp"
#include "breeding/generations.hpp"
#include "breeding/graft.hpp"
#include "breeding/mutate.hpp"
#include "breeding/new_population.hpp"
#include "breeding/summary.hpp"
#include "formats/dancer_file.hpp"
#include "formats/input_kinds.hpp"
#include "formats/population_file.hpp"
#include "motion/builtin_channel_maps.hpp"
#include "motion/motion_model.hpp"
#include "song/hearing_json.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using formats::PopulationFile;

motion::Motion motion_named(const std::string& model, std::optional<bool> grounded) {
  const auto parsed = motion::motion_model_from_name(model);
  if (!parsed) throw py::value_error("unknown motion '" + model + "' (choose musical or paper)");
  motion::Motion motion = motion::motion_with_defaults(*parsed);
  if (grounded) motion.grounded = *grounded;
  return motion;
}

std::string model_name(const motion::Motion& motion) {
  return std::string(motion::motion_model_name(motion.model));
}

InputKind kind_named(const std::string& name) {
  const auto kind = formats::input_kind_from_name(name);
  if (!kind) throw py::value_error("unknown kind '" + name + "' (choose audio or midi)");
  return *kind;
}

// A dancer file read and checked by check_dancer, with the name errors give it.
struct CheckedDancer {
  formats::DancerFile dancer;
  std::string name;
};

CheckedDancer check_dancer(const std::string& text, const std::string& name,
                           const PopulationFile* population,
                           const std::optional<std::string>& song_kind,
                           const std::string& song_name) {
  std::optional<breeding::FitTarget> target;
  if (population) target = breeding::population_dancers(*population);
  CheckedDancer checked{breeding::read_dancer({text, name}, target), name};
  if (song_kind) {
    breeding::check_fits(checked.dancer, name,
                         breeding::song_of_kind(kind_named(*song_kind), song_name));
  }
  return checked;
}

py::list lineage_of(const neat::Population& population) {
  py::list generations;
  std::size_t index = 0;
  for (const auto& g : breeding::lineage(population, motion::humanoid_34())) {
    py::dict d;
    d["generation"] = index++;
    d["parent"] = g.parent;
    d["breeding"] = std::string(formats::breeding_name(g.breeding));
    d["pick"] = g.pick;
    d["power"] = g.power;
    d["parts"] = g.parts;
    d["outputs"] = g.outputs;
    d["children"] = g.children;
    generations.append(d);
  }
  return generations;
}

py::list summary(const neat::Population& population) {
  py::list dancers;
  for (const auto& dancer : breeding::summarize(population)) {
    py::list parents;
    for (const auto& p : dancer.parents) parents.append(py::make_tuple(p.generation, p.slot));
    py::dict d;
    d["nodes"] = dancer.nodes;
    d["connections"] = dancer.connections;
    d["enabled_connections"] = dancer.enabled_connections;
    d["parents"] = parents;
    dancers.append(d);
  }
  return dancers;
}

void bind_checked_dancer(py::module_& m) {
  py::class_<CheckedDancer>(m, "DancerFile",
                            "A dancer file as check_dancer read it: what it hears and its counts.")
      .def_property_readonly("kind",
                             [](const CheckedDancer& d) {
                               return std::string(formats::input_kind_name(d.dancer.kind));
                             })
      .def_property_readonly(
          "hearing",
          [](const CheckedDancer& d) { return song::hearing_from_json(d.dancer.hearing, d.name); },
          "How the dancer hears audio songs (InputError naming the file when its settings are "
          "bad).")
      .def_property_readonly("inputs",
                             [](const CheckedDancer& d) { return d.dancer.genome.shape().inputs; })
      .def_property_readonly("outputs",
                             [](const CheckedDancer& d) { return d.dancer.genome.shape().outputs; })
      .def_property_readonly("channel_map",
                             [](const CheckedDancer& d) { return d.dancer.channel_map; })
      .def_property_readonly("motion",
                             [](const CheckedDancer& d) { return model_name(d.dancer.motion); })
      .def_property_readonly("grounded",
                             [](const CheckedDancer& d) { return d.dancer.motion.grounded; })
      .def_property_readonly("name", [](const CheckedDancer& d) { return d.dancer.metadata.name; })
      .def_property_readonly("file", [](const CheckedDancer& d) { return d.name; });
}

}  // namespace

void bind_population(py::module_& m) {
  py::class_<PopulationFile>(m, "Population", R"doc(Five dancers and every generation bred so far.

Dancers are numbered 0 to 4 here (the add-on shows 1 to 5). Generations form a
tree: going back and breeding again starts a new branch; nothing is lost.
The same seed and the same calls give the same dancers on any machine.)doc")
      .def_static(
          "new_random",
          [](std::uint64_t seed, const std::string& kind, const audio::HearingParams& hearing,
             const std::string& motion, std::optional<bool> grounded) {
            return breeding::new_population({.seed = seed,
                                             .kind = kind_named(kind),
                                             .hearing = hearing,
                                             .motion = motion_named(motion, grounded)});
          },
          py::arg("seed"), py::arg("kind") = "audio", py::arg("hearing") = audio::musical_preset(),
          py::arg("motion") = "musical", py::arg("grounded") = py::none(),
          "A random first generation (ValueError for hearing out of range). motion: 'musical'\n"
          "(the default) or 'paper'; grounded: feet on the floor (default: for musical).")
      .def_static(
          "from_dancers",
          [](std::uint64_t seed, const std::vector<std::string>& texts,
             const std::vector<std::string>& names) {
            std::vector<breeding::DancerText> dancers;
            for (std::size_t i = 0; i < texts.size(); ++i)
              dancers.push_back({texts[i], i < names.size()
                                               ? names[i]
                                               : "<dancer " + std::to_string(i + 1) + ">"});
            return breeding::population_from_dancers(dancers, seed);
          },
          py::arg("seed"), py::arg("dancers"), py::arg("names") = std::vector<std::string>{},
          "A first generation from 1 to 5 saved dancer files (their JSON texts, named by `names`\n"
          "in errors); mutants fill free slots. Each must fit the first (check_dancer).")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& name) {
            return formats::parse_population(text, name);
          },
          py::arg("text"), py::arg("name") = "<memory>",
          "Reads a population file's text. Raises InputError naming `name` and the problem.")
      .def("to_json", [](const PopulationFile& f) { return formats::format_population(f); })
      .def_property_readonly("kind",
                             [](const PopulationFile& f) {
                               return std::string(formats::input_kind_name(f.population.kind()));
                             })
      .def_property_readonly("generation",
                             [](const PopulationFile& f) { return f.population.current_index(); })
      .def_property_readonly(
          "generation_count",
          [](const PopulationFile& f) { return f.population.generation_count(); })
      .def_property_readonly("parent_generation",
                             [](const PopulationFile& f) { return f.population.current().parent; })
      .def_property_readonly(
          "child_generation",
          [](const PopulationFile& f) { return breeding::newest_child(f.population); })
      .def_property_readonly(
          "motion", [](const PopulationFile& f) { return model_name(f.motion); },
          "How the dancers move: 'musical' or 'paper' (files made before the motion models: "
          "paper).")
      .def_property_readonly(
          "grounded", [](const PopulationFile& f) { return f.motion.grounded; },
          "Whether the dancers' feet are put on the floor (a root translation per frame).")
      .def_property(
          "hearing",
          [](const PopulationFile& f) {
            return song::hearing_from_json(f.hearing, "<population>");
          },
          [](PopulationFile& f, const audio::HearingParams& p) {
            audio::validate(p);
            f.hearing = song::hearing_to_json(p);
          },
          "How the dancers hear audio songs (stored with the population).")
      .def_property(
          "song", [](const PopulationFile& f) { return f.song.dump(); },
          [](PopulationFile& f, const std::string& json) {
            auto parsed = nlohmann::json::parse(json, nullptr, false);
            if (!parsed.is_object()) throw py::value_error("song must be a JSON object");
            f.song = std::move(parsed);
          },
          "The add-on's song settings, as a JSON object text, kept with the population.")
      .def(
          "mutate",
          [](PopulationFile& f, std::size_t dancer, std::optional<double> power,
             std::optional<std::string> parts, const song::Heard* song) {
            // With a song, 24 candidates dance its clips (some 20 ms): others may run.
            std::optional<py::gil_scoped_release> release;
            if (song) release.emplace();
            breeding::mutate(f, {.pick = dancer, .power = power, .parts = parts, .song = song});
          },
          py::arg("dancer"), py::arg("power") = py::none(), py::arg("parts") = py::none(),
          py::arg("song") = py::none(),
          "Keep dancer (0-4); the other four become its mutants. Power in [0, 1]. With parts "
          "(e.g. \"arms,legs\"), only those body parts change; ValueError for an unknown part. "
          "With song (the Song the population dances to), the four shown are the most different "
          "of 24 candidates (variants worth looking at); without, four plain mutants.")
      .def(
          "graft",
          [](PopulationFile& f, std::size_t dancer, const std::string& parts) {
            breeding::graft(f, dancer, parts);
          },
          py::arg("dancer"), py::arg("parts"),
          "Every other dancer takes dancer (0-4)'s body parts (e.g. \"arms\") and keeps the "
          "rest of itself, as a new generation. ValueError for an unknown part.")
      .def(
          "crossover",
          [](PopulationFile& f, std::size_t dancer) { f.population.crossover(dancer); },
          py::arg("dancer"), "Each other dancer becomes the child of dancer (0-4) and itself.")
      .def(
          "load_dancer",
          [](PopulationFile& f, std::size_t dancer, const std::string& text,
             const std::string& name) {
            breeding::load_dancer(f, dancer, {text, name});
          },
          py::arg("dancer"), py::arg("text"), py::arg("name") = "<memory>",
          "A saved dancer file's text into slot dancer (0-4), as a new generation; the others "
          "stay. InputError naming `name` when it does not fit (check_dancer).")
      .def(
          "check_song",
          [](const PopulationFile& f, const std::string& song_kind, const std::string& song_name) {
            breeding::check_song(f.population, kind_named(song_kind), song_name);
          },
          py::arg("song_kind"), py::arg("song_name"),
          "InputError naming song_name unless the dancers hear songs of song_kind (audio|midi).")
      .def(
          "go_to", [](PopulationFile& f, std::size_t g) { f.population.go_to(g); },
          py::arg("generation"))
      .def(
          "back", [](PopulationFile& f) { return breeding::go_back(f.population); },
          "To the generation this one was bred from; False at the first.")
      .def(
          "forward", [](PopulationFile& f) { return breeding::go_forward(f.population); },
          "To the newest generation bred from this one; False when there is none.")
      .def(
          "dancer_json",
          [](const PopulationFile& f, std::size_t dancer, const std::string& name) {
            return formats::format_dancer(breeding::dancer_file_of(f, dancer, name));
          },
          py::arg("dancer"), py::arg("name"), "A dancer file's text for dancer (0-4).")
      .def(
          "lineage", [](const PopulationFile& f) { return lineage_of(f.population); },
          "Every generation, in creation order: a dict of generation, parent (None for the "
          "first), breeding ('random', 'founders', 'mutation', 'crossover', 'loaded', 'graft'), "
          "pick (0-4 or None), power (or None), parts (e.g. 'arms' for a graft or a "
          "parts-mutation, '' otherwise), outputs (those parts' channels) and children "
          "(generations bred from it, oldest first).")
      .def(
          "summary", [](const PopulationFile& f) { return summary(f.population); },
          "Per dancer: nodes, connections, enabled_connections, parents [(generation, dancer)].")
      .def("__eq__", [](const PopulationFile& a, const PopulationFile& b) {
        return a.population == b.population && a.hearing == b.hearing && a.song == b.song &&
               a.motion == b.motion;
      });

  bind_checked_dancer(m);
  m.def("check_dancer", &check_dancer, py::arg("text"), py::arg("name") = "<memory>",
        py::arg("population") = nullptr, py::arg("song_kind") = py::none(),
        py::arg("song_name") = "the song",
        R"doc(Reads a dancer file's text and checks that it fits: the population's
dancers when one is given (the kind of song they hear, their input and output
counts, how they move), else a standard dancer of its own kind; and, with song_kind ("audio" or
"midi"), a song of that kind, named song_name in errors.

Returns the DancerFile (kind, hearing, motion, inputs, outputs, ...). Raises
InputError naming `name` and the problem, e.g. "this dancer hears midi songs,
but the population hears audio songs" or "this dancer moves with the paper
model, but the population's dancers move with the musical model, grounded" (the
one check the core, the command line and the add-on share:
cpp/breeding/fits.hpp).)doc");
}

}  // namespace dancevo::bindings
