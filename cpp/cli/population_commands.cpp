// dancevo population new|mutate|crossover|graft|show (mutate --parts: only some body parts;
// --song: the four variants worth looking at, breeding/variants.hpp):
// breeding from scripts, one population file in, one out. Dancers count 1 to 5, as the user sees
// them. A thin adapter over cpp/breeding, which the Python module shares.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "breeding/graft.hpp"
#include "breeding/mutate.hpp"
#include "breeding/new_population.hpp"
#include "breeding/summary.hpp"
#include "breeding/variants.hpp"
#include "cli/commands.hpp"
#include "cli/hearing_options.hpp"
#include "cli/motion_options.hpp"
#include "cli/song_for_file.hpp"
#include "formats/input_kinds.hpp"
#include "formats/population_file.hpp"
#include "motion/builtin_channel_maps.hpp"

namespace dancevo::cli {

namespace {

struct NewOptions {
  std::uint64_t seed = 0;
  std::vector<std::filesystem::path> founders;
  std::string kind = "audio";
  HearingOptions hearing;
  MotionOptions motion;
  std::filesystem::path output;
};

struct BreedOptions {
  std::filesystem::path input, output;
  std::size_t pick = 0;  // 1..5
  std::optional<double> power;
  std::optional<std::string> parts;           // "arms,legs": a parts-mutation
  std::optional<std::filesystem::path> song;  // the four variants worth looking at on it
  bool plain = false;                         // plain mutants even with a song
};

struct ShowOptions {
  std::filesystem::path input;
  bool json = false;
};

InputKind kind_from(const std::string& name) {
  const auto kind = formats::input_kind_from_name(name);
  if (!kind) throw std::invalid_argument("unknown --kind '" + name + "' (choose audio or midi)");
  return *kind;
}

formats::PopulationFile new_population(const NewOptions& o) {
  if (!o.founders.empty()) {
    // Founders keep dancing as they were bred to: their file says how.
    if (o.motion.given())
      throw std::invalid_argument(
          "--motion and --grounding do not apply with --from: the dancers move as their files say");
    return breeding::population_from_dancer_files(o.founders, o.seed);
  }
  const InputKind kind = kind_from(o.kind);
  // The hearing options only matter (and are only checked) for audio.
  return breeding::new_population(
      {.seed = o.seed,
       .kind = kind,
       .hearing = kind == InputKind::audio ? o.hearing.resolve() : audio::musical_preset(),
       .motion = o.motion.resolve()});
}

void run_new(const NewOptions& o) {
  formats::write_population_file(o.output, new_population(o));
  std::cout << o.output.string() << ": a new population, seed " << o.seed << "\n";
}

struct GraftOptions {
  std::filesystem::path input, output;
  std::size_t pick = 0;  // 1..5
  std::string parts;
};

void run_graft(const GraftOptions& o) {
  auto file = formats::read_population_file(o.input);
  breeding::graft(file, o.pick - 1, o.parts);
  formats::write_population_file(o.output, file);
  std::cout << o.output.string() << ": generation " << file.population.current_index()
            << " by grafting dancer " << o.pick << "'s " << o.parts << " onto the others\n";
}

void run_breed(const BreedOptions& o, bool mutation) {
  auto file = formats::read_population_file(o.input);
  const std::size_t slot = o.pick - 1;
  std::optional<song::Heard> heard;
  if (mutation && o.song && !o.plain)
    heard = hear_for_file(o.input, file.population.kind(), file.hearing, *o.song);
  if (mutation) {
    breeding::mutate(
        file,
        {.pick = slot, .power = o.power, .parts = o.parts, .song = heard ? &*heard : nullptr});
  } else {
    file.population.crossover(slot);
  }
  formats::write_population_file(o.output, file);
  std::cout << o.output.string() << ": generation " << file.population.current_index() << " by "
            << (mutation ? "mutating" : "crossing over") << " dancer " << o.pick
            << (o.parts ? " (" + *o.parts + ")" : std::string())
            << (heard ? ", the four most different of " +
                            std::to_string(breeding::VariantOptions{}.candidates)
                      : std::string(mutation ? ", plain mutants" : ""))
            << "\n";
}

nlohmann::json describe(const formats::PopulationFile& file) {
  const auto& population = file.population;
  nlohmann::json dancers = nlohmann::json::array();
  const auto summary = breeding::summarize(population);
  for (std::size_t slot = 0; slot < summary.size(); ++slot) {
    nlohmann::json parents = nlohmann::json::array();
    for (const auto& p : summary[slot].parents)
      parents.push_back({{"generation", p.generation}, {"dancer", p.slot + 1}});
    dancers.push_back({{"dancer", slot + 1},
                       {"nodes", summary[slot].nodes},
                       {"connections", summary[slot].connections},
                       {"enabled_connections", summary[slot].enabled_connections},
                       {"parents", parents}});
  }
  nlohmann::json lineage = nlohmann::json::array();
  for (const auto& g : breeding::lineage(population, motion::humanoid_34())) {
    nlohmann::json entry = {{"breeding", std::string(formats::breeding_name(g.breeding))},
                            {"parent", g.parent ? nlohmann::json(*g.parent) : nlohmann::json()},
                            {"pick", g.pick ? nlohmann::json(*g.pick + 1) : nlohmann::json()},
                            {"power", g.power ? nlohmann::json(*g.power) : nlohmann::json()},
                            {"children", g.children}};
    if (!g.parts.empty()) entry["parts"] = g.parts;
    lineage.push_back(entry);
  }
  return {{"kind", formats::input_kind_name(population.kind())},
          {"motion", std::string(motion::motion_model_name(file.motion.model))},
          {"grounded", file.motion.grounded},
          {"generation", population.current_index()},
          {"generations", population.generation_count()},
          {"dancers", dancers},
          {"lineage", lineage}};
}

void run_show(const ShowOptions& o) {
  const auto summary = describe(formats::read_population_file(o.input));
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  std::printf("%s: %s population at generation %zu (%zu generations kept), motion %s%s\n",
              o.input.string().c_str(), summary["kind"].get<std::string>().c_str(),
              summary["generation"].get<std::size_t>(), summary["generations"].get<std::size_t>(),
              summary["motion"].get<std::string>().c_str(),
              summary["grounded"].get<bool>() ? ", grounded" : "");
  std::printf("dancer  nodes  connections  enabled  parents\n");
  for (const auto& d : summary["dancers"]) {
    std::string parents;
    for (const auto& p : d["parents"])
      parents += (parents.empty() ? "" : ", ") + std::string("generation ") +
                 std::to_string(p["generation"].get<std::size_t>()) + " dancer " +
                 std::to_string(p["dancer"].get<std::size_t>());
    std::printf("%6zu  %5zu  %11zu  %7zu  %s\n", d["dancer"].get<std::size_t>(),
                d["nodes"].get<std::size_t>(), d["connections"].get<std::size_t>(),
                d["enabled_connections"].get<std::size_t>(),
                parents.empty() ? "-" : parents.c_str());
  }
}

void add_pick(CLI::App& command, std::size_t& pick) {
  command.add_option("--pick", pick, "The dancer, 1 to 5")->required()->check(CLI::Range(1, 5));
}

}  // namespace

void add_population_commands(CLI::App& app) {
  CLI::App* population = app.add_subcommand("population", "Make and breed populations of five");
  population->require_subcommand(1);

  auto made = std::make_shared<NewOptions>();
  CLI::App* create =
      population->add_subcommand("new", "A new population, random or from saved dancers");
  create->add_option("--seed", made->seed, "The random generator's seed")->required();
  create->add_option("--from", made->founders, "Saved dancer files to start from (up to 5)")
      ->check(CLI::ExistingFile);
  create->add_option("--kind", made->kind, "audio or midi (a random population)")
      ->capture_default_str();
  made->hearing.add_to(*create);
  made->motion.add_to(*create, "default: musical");
  create->add_option("-o,--output", made->output, "The population file to write")->required();
  create->callback([made] { run_new(*made); });

  for (const bool mutation : {true, false}) {
    auto options = std::make_shared<BreedOptions>();
    CLI::App* breed = population->add_subcommand(
        mutation ? "mutate" : "crossover",
        mutation ? "Keep the picked dancer, replace the other four by its mutants"
                 : "Replace each other dancer by its child with the picked one");
    breed->add_option("POPULATION", options->input, "The population file")->required();
    add_pick(*breed, options->pick);
    if (mutation) {
      breed->add_option("--power", options->power, "Mutation power, 0 to 1")
          ->check(CLI::Range(0.0, 1.0));
      breed->add_option("--parts", options->parts,
                        "Change only these body parts, e.g. arms,legs (head, torso, arm.L, "
                        "arm.R, leg.L, leg.R, arms, legs, all); the rest dances as before");
      breed
          ->add_option("--song", options->song,
                       "The song the population dances to: of many mutants, keep the four "
                       "that differ most (without it: four plain mutants)")
          ->check(CLI::ExistingFile);
      breed->add_flag("--plain", options->plain, "Four plain random mutants, even with --song");
    }
    breed->add_option("-o,--output", options->output, "The population file to write")->required();
    breed->callback([options, mutation] { run_breed(*options, mutation); });
  }

  auto grafted = std::make_shared<GraftOptions>();
  CLI::App* graft = population->add_subcommand(
      "graft", "Give every other dancer the picked dancer's body parts, keeping the rest");
  graft->add_option("POPULATION", grafted->input, "The population file")->required();
  add_pick(*graft, grafted->pick);
  graft
      ->add_option("--parts", grafted->parts,
                   "The parts to graft, e.g. arms (head, torso, arm.L, arm.R, leg.L, leg.R, "
                   "arms, legs, all)")
      ->required();
  graft->add_option("-o,--output", grafted->output, "The population file to write")->required();
  graft->callback([grafted] { run_graft(*grafted); });

  auto shown = std::make_shared<ShowOptions>();
  CLI::App* show = population->add_subcommand("show", "The dancers of the current generation");
  show->add_option("POPULATION", shown->input, "The population file")->required();
  show->add_flag("--json", shown->json, "Print the same as JSON");
  show->callback([shown] { run_show(*shown); });
}

}  // namespace dancevo::cli
