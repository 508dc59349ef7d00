// The population of five, as the add-on breeds it: every call is quick
// (microseconds), so the GIL is kept; files travel as JSON text, which the
// add-on stores in the .blend.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings/module_parts.hpp"
#include "common/errors.hpp"
#include "formats/dancer_file.hpp"
#include "formats/input_kinds.hpp"
#include "formats/population_file.hpp"
#include "song/hearing_json.hpp"

namespace py = pybind11;

namespace dancevo::bindings {

namespace {

using formats::PopulationFile;

InputKind kind_named(const std::string& name) {
  const auto kind = formats::input_kind_from_name(name);
  if (!kind) throw py::value_error("unknown kind '" + name + "' (choose audio or midi)");
  return *kind;
}

// A dancer file made for another body (other output count) or other inputs is refused with the
// file's name: the core's own check (Population::load, from_founders) cannot name it.
void require_shape(const neat::Genome& dancer, const neat::GenomeShape& wanted,
                   const std::string& name) {
  const auto shape = dancer.shape();
  if (shape == wanted) return;
  throw InputError(name,
                   "this dancer has " + std::to_string(shape.inputs) + " inputs and " +
                       std::to_string(shape.outputs) + " outputs, but the dancers here have " +
                       std::to_string(wanted.inputs) + " and " + std::to_string(wanted.outputs) +
                       " (it was made for another body or another kind of song)");
}

// The generation a step forward leads to: the newest one bred from the current.
std::optional<std::size_t> newest_child(const neat::Population& population) {
  std::optional<std::size_t> child;
  for (std::size_t g = 0; g < population.generation_count(); ++g)
    if (population.generation(g).parent == population.current_index()) child = g;
  return child;
}

py::list summary(const neat::Population& population) {
  py::list dancers;
  for (std::size_t slot = 0; slot < neat::kPopulationSize; ++slot) {
    const auto& dancer = population.dancer(slot);
    py::list parents;
    for (const auto& p : dancer.parents) parents.append(py::make_tuple(p.generation, p.slot));
    py::dict d;
    d["nodes"] = dancer.genome.nodes.size();
    d["connections"] = dancer.genome.connections.size();
    d["enabled_connections"] = dancer.genome.enabled_connection_count();
    d["parents"] = parents;
    dancers.append(d);
  }
  return dancers;
}

}  // namespace

void bind_population(py::module_& m) {
  py::class_<PopulationFile>(m, "Population", R"doc(Five dancers and every generation bred so far.

Dancers are numbered 0 to 4 here (the add-on shows 1 to 5). Generations form a
tree: going back and breeding again starts a new branch; nothing is lost.
The same seed and the same calls give the same dancers on any machine.)doc")
      .def_static(
          "new_random",
          [](std::uint64_t seed, const std::string& kind, const audio::HearingParams& hearing) {
            const InputKind k = kind_named(kind);
            PopulationFile file{.population =
                                    neat::Population::random(k, formats::dancer_shape(k), seed)};
            if (k == InputKind::audio) file.hearing = song::hearing_to_json(hearing);
            return file;
          },
          py::arg("seed"), py::arg("kind") = "audio", py::arg("hearing") = audio::musical_preset(),
          "A random first generation.")
      .def_static(
          "from_dancers",
          [](std::uint64_t seed, const std::vector<std::string>& texts,
             const std::vector<std::string>& names) {
            if (texts.empty() || texts.size() > neat::kPopulationSize)
              throw py::value_error("a population starts from 1 to 5 dancers");
            std::vector<neat::Genome> genomes;
            std::optional<formats::DancerFile> first;
            for (std::size_t i = 0; i < texts.size(); ++i) {
              const std::string name =
                  i < names.size() ? names[i] : "<dancer " + std::to_string(i + 1) + ">";
              auto dancer = formats::parse_dancer(texts[i], name);
              if (first && dancer.kind != first->kind)
                throw InputError(name, "hears another kind of song than the first dancer");
              require_shape(dancer.genome, formats::dancer_shape(dancer.kind), name);
              genomes.push_back(dancer.genome);
              if (!first) first = std::move(dancer);
            }
            PopulationFile file{
                .population = neat::Population::from_founders(
                    first->kind, formats::dancer_shape(first->kind), genomes, seed)};
            file.hearing = first->hearing;
            return file;
          },
          py::arg("seed"), py::arg("dancers"), py::arg("names") = std::vector<std::string>{},
          "A first generation from saved dancer files (their JSON texts); mutants fill free slots.")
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
      .def_property_readonly("child_generation",
                             [](const PopulationFile& f) { return newest_child(f.population); })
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
          [](PopulationFile& f, std::size_t dancer, std::optional<double> power) {
            if (power)
              f.population.mutate(dancer, *power);
            else
              f.population.mutate(dancer);
          },
          py::arg("dancer"), py::arg("power") = py::none(),
          "Keep dancer (0-4); the other four become its mutants. Power in [0, 1].")
      .def(
          "crossover",
          [](PopulationFile& f, std::size_t dancer) { f.population.crossover(dancer); },
          py::arg("dancer"), "Each other dancer becomes the child of dancer (0-4) and itself.")
      .def(
          "load_dancer",
          [](PopulationFile& f, std::size_t dancer, const std::string& text,
             const std::string& name) {
            const auto loaded = formats::parse_dancer(text, name);
            if (loaded.kind != f.population.kind())
              throw InputError(name,
                               std::string("this dancer hears ") +
                                   std::string(formats::input_kind_name(loaded.kind)) +
                                   " songs, the population " +
                                   std::string(formats::input_kind_name(f.population.kind())));
            require_shape(loaded.genome, f.population.shape(), name);
            f.population.load(dancer, loaded.genome);
          },
          py::arg("dancer"), py::arg("text"), py::arg("name") = "<memory>",
          "A saved dancer file's text into slot dancer (0-4), as a new generation; the others "
          "stay.")
      .def(
          "go_to", [](PopulationFile& f, std::size_t g) { f.population.go_to(g); },
          py::arg("generation"))
      .def(
          "back",
          [](PopulationFile& f) {
            const auto parent = f.population.current().parent;
            if (parent) f.population.go_to(*parent);
            return parent.has_value();
          },
          "To the generation this one was bred from; False at the first.")
      .def(
          "forward",
          [](PopulationFile& f) {
            const auto child = newest_child(f.population);
            if (child) f.population.go_to(*child);
            return child.has_value();
          },
          "To the newest generation bred from this one; False when there is none.")
      .def(
          "dancer_json",
          [](const PopulationFile& f, std::size_t dancer, const std::string& name) {
            return formats::format_dancer(
                formats::extract_dancer(f.population, dancer, name, f.hearing));
          },
          py::arg("dancer"), py::arg("name"), "A dancer file's text for dancer (0-4).")
      .def(
          "summary", [](const PopulationFile& f) { return summary(f.population); },
          "Per dancer: nodes, connections, enabled_connections, parents [(generation, dancer)].")
      .def("__eq__", [](const PopulationFile& a, const PopulationFile& b) {
        return a.population == b.population && a.hearing == b.hearing && a.song == b.song;
      });
}

}  // namespace dancevo::bindings
