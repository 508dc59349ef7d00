#pragma once
// The interactive population of five dancers (Dubbin & Stanley 2010) and the
// tree of every generation bred so far.
//
// - Slots and picks are 0-based here (0..4); the command line and the add-on
//   show them as 1..5.
// - Generations are never discarded. Each records the generation it was bred
//   from, so they form a tree; `current` points at one of them. go_to() moves
//   the pointer back (or anywhere); the next mutate()/crossover() breeds from
//   there and appends a new generation, a new branch of the tree, while the
//   generations bred before stay as they were. Generation numbers are creation
//   order, which is always parent-before-child.
// - The random generator and the innovation counters live in the population
//   and only move forward, whatever branch is bred: the same seed and the same
//   sequence of calls (picks, powers, go_to()) give bit-identical populations
//   on any machine, and breeding twice from one generation gives two different
//   sets of children.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/input_matrix.hpp"
#include "neat/genome.hpp"
#include "neat/innovation_history.hpp"
#include "neat/mutation_scope.hpp"
#include "neat/parameters.hpp"
#include "neat/random.hpp"

namespace dancevo::neat {

inline constexpr std::size_t kPopulationSize = 5;

// A dancer's place in the tree.
struct SlotRef {
  std::size_t generation = 0;
  std::size_t slot = 0;  // 0-based
  friend bool operator==(const SlotRef&, const SlotRef&) = default;
};

struct Dancer {
  Genome genome;
  // Empty for a founder; one entry for a copy or a mutant; two for a
  // crossover child (the picked parent first). Founders' mutants in the first
  // generation point at the founder in that same generation.
  std::vector<SlotRef> parents;
  friend bool operator==(const Dancer&, const Dancer&) = default;
};

enum class Breeding {
  random,     // first generation, random weights
  founders,   // first generation, from saved dancers (mutants fill free slots)
  mutation,   // mutate(pick)
  crossover,  // crossover(pick)
  loaded,     // load(slot, genome): a saved dancer put into one slot, the others kept
  graft,      // graft(pick, outputs): the others take the pick's outputs (body parts)
};

struct Generation {
  std::optional<std::size_t> parent;  // the generation bred from; none for the first
  Breeding breeding = Breeding::random;
  std::optional<std::size_t> pick;  // the slot picked in the parent
  std::optional<double> power;      // the mutation power used, when mutants were made
  // A graft's grafted outputs, or the outputs a parts-mutation changed
  // (0-based, ascending); empty for every other generation, and for a
  // mutation of the whole body.
  std::vector<std::size_t> outputs;
  std::array<Dancer, kPopulationSize> dancers;
  friend bool operator==(const Generation&, const Generation&) = default;
};

// Everything a population is, as plain data: what the population file holds.
struct PopulationState {
  InputKind kind = InputKind::audio;
  GenomeShape shape;
  NeatParameters parameters;
  Random::State random{};
  NodeId next_node_id = 0;
  Innovation next_innovation = 0;
  std::vector<Generation> generations;
  std::size_t current = 0;
  friend bool operator==(const PopulationState&, const PopulationState&) = default;
};

// Why the state is inconsistent (no generations, a bad genome, a genome whose
// shape differs, lineage pointing forward or out of range, innovation counters
// not beyond every number in use, ...), or nullopt. The
// message describes the place, e.g. "generation 3, slot 2: ...".
std::optional<std::string> find_population_problem(const PopulationState& state);

class Population {
 public:
  // Five minimal genomes with random weights. Throws std::invalid_argument for
  // bad parameters.
  static Population random(InputKind kind, const GenomeShape& shape, std::uint64_t seed,
                           const NeatParameters& parameters = {});

  // Saved dancers as the first generation: founders fill slots 0.. in order,
  // the remaining slots get mutants of the founders in turn (slot k gets a
  // mutant of founder (k - founders) % founders). The founders' hidden node ids
  // and innovation numbers are renumbered into this population's history (their
  // structure and weights are untouched), since each file comes from its own
  // numbering. Throws std::invalid_argument for 0 or more than 5 founders,
  // shapes that differ from `shape`, or a bad genome.
  static Population from_founders(InputKind kind, const GenomeShape& shape,
                                  std::span<const Genome> founders, std::uint64_t seed,
                                  const NeatParameters& parameters = {});

  // Throws std::invalid_argument naming the problem (find_population_problem).
  explicit Population(PopulationState state);
  PopulationState state() const;

  InputKind kind() const noexcept { return kind_; }
  const GenomeShape& shape() const noexcept { return shape_; }
  const NeatParameters& parameters() const noexcept { return parameters_; }
  // Throws std::invalid_argument for bad parameters. Affects later breeding only.
  void set_parameters(const NeatParameters& parameters);

  std::size_t generation_count() const noexcept { return generations_.size(); }
  const Generation& generation(std::size_t index) const { return generations_.at(index); }
  const std::vector<Generation>& generations() const noexcept { return generations_; }
  std::size_t current_index() const noexcept { return current_; }
  const Generation& current() const noexcept { return generations_[current_]; }
  const Dancer& dancer(std::size_t slot) const { return current().dancers.at(slot); }

  // Makes an earlier (or any) generation current; std::out_of_range if none.
  void go_to(std::size_t generation);

  // The picked dancer (0-based) stays as it is; the other four become its
  // mutants. With no power given, parameters().mutation.power. Appends the new
  // generation, makes it current and returns it. std::out_of_range for a pick
  // outside 0..4, std::invalid_argument for a power outside [0, 1].
  const Generation& mutate(std::size_t pick);
  const Generation& mutate(std::size_t pick, double power);

  // A parts-mutation: the variants change only `outputs` (0-based output
  // indices, e.g. motion::part_channels of "arms"); every other output computes
  // exactly what the picked dancer's does, bit for bit, on any song
  // (mutation_scope.hpp says how). All outputs given is mutate(pick, power)
  // exactly. Throws std::invalid_argument for no outputs, std::out_of_range
  // for an output outside the shape, as mutate() for the pick and the power.
  const Generation& mutate(std::size_t pick, double power, std::span<const std::size_t> outputs);

  // Names the kPopulationSize - 1 variants to show, as distinct indices into
  // the candidates, in the order they fill the free slots.
  using VariantChooser = std::function<std::vector<std::size_t>(
      const Genome& parent, std::span<const Genome> candidates)>;

  // One candidate of mutate_choosing: the outputs it may change (empty: the
  // whole body, else a parts-mutation as above) and the power it is drawn at.
  // With `whole_body_power` > 0, every weight of the network may first be
  // perturbed at that power (a weights-only whole-body mutation: the candidate
  // still makes one mutation's structural changes, in its outputs).
  struct Candidate {
    std::vector<std::size_t> outputs;
    double power = 0.5;
    double whole_body_power = 0.0;
  };

  // mutate() with a choice: draws one mutant of the pick per entry of
  // `candidates`, one after the other with this population's generator exactly
  // as mutate() draws its four, and keeps the four `choose` names (the breeding
  // layer's variants.hpp chooses the four that differ most). The generation
  // records `power` (the click's). With 4 whole-body entries at `power` and
  // choose() = {0, 1, 2, 3} this is mutate() exactly. Throws as mutate() (also
  // for a candidate's power), and std::invalid_argument for fewer than 4
  // candidates or a choice that is not 4 distinct candidates.
  const Generation& mutate_choosing(std::size_t pick, double power,
                                    std::span<const Candidate> candidates,
                                    const VariantChooser& choose);

  // The picked dancer stays; every other slot gets the child of the picked
  // dancer (the chosen parent) and that slot's dancer.
  const Generation& crossover(std::size_t pick);

  // A graft (neat/graft.hpp): the picked dancer stays; every other dancer
  // takes its `outputs` (0-based, e.g. motion::part_channels of "arms") and
  // keeps the rest of itself, so the grafted outputs compute exactly what the
  // pick's do and the others what they did. Each grafted dancer's parents are
  // itself (first) and the pick. Throws std::out_of_range for a pick or an
  // output outside the shape, std::invalid_argument for no outputs.
  const Generation& graft(std::size_t pick, std::span<const std::size_t> outputs);

  // A saved dancer (for instance from another song) into `slot` as a new
  // generation; the other four stay as they are. Its hidden node ids and
  // innovation numbers are renumbered into this population's history, as for
  // founders, so it breeds with the others. Throws std::out_of_range for a slot
  // outside 0..4, std::invalid_argument for a broken genome or other counts.
  const Generation& load(std::size_t slot, const Genome& dancer);

  const Random& random() const noexcept { return random_; }
  const InnovationHistory& history() const noexcept { return history_; }

  friend bool operator==(const Population& a, const Population& b) {
    return a.state() == b.state();
  }

 private:
  Population(InputKind kind, const GenomeShape& shape, const NeatParameters& parameters,
             std::uint64_t seed);
  // Scope of a parts-mutation of `outputs` (none: every output, the whole body).
  std::optional<MutationScope> scope_of(std::size_t pick,
                                        std::span<const std::size_t> outputs) const;
  // Draws one mutant per candidate, in the scope given for it (null: the whole
  // body; the generation records `power`), and keeps the four `choose` names
  // (null: the first four).
  const Generation& mutate_scoped(std::size_t pick, double power,
                                  std::span<const Candidate> candidates,
                                  std::span<const MutationScope* const> scopes,
                                  const VariantChooser* choose,
                                  std::vector<std::size_t> changed_outputs);
  // A new generation bred from the current one (its dancers still to fill).
  Generation begin_child(Breeding breeding, std::size_t pick);
  const Generation& append(Generation generation);

  InputKind kind_;
  GenomeShape shape_;
  NeatParameters parameters_;
  Random random_;
  InnovationHistory history_;
  std::vector<Generation> generations_;
  std::size_t current_ = 0;
};

}  // namespace dancevo::neat
