#pragma once
// NEAT's mutations. Each takes the genome to change, the population's
// innovation history (for structural changes) and its generator.
#include "neat/genome.hpp"
#include "neat/innovation_history.hpp"
#include "neat/mutation_scope.hpp"
#include "neat/parameters.hpp"
#include "neat/random.hpp"

namespace dancevo::neat {

// What one mutate() call did, for callers and tests that want to know.
struct MutationSummary {
  bool weights_mutated = false;
  bool toggled = false;
  bool connection_added = false;
  bool node_added = false;
};

// The calibrated mutation power: how strongly weights move at the slider's
// power p in [0, 1],
//
//   weight_step(p) = 0.105 p - 0.135 p^2 + 0.33 p^3:
//     0 at 0, 0.0095 at 0.1, 0.06 at 0.5, 0.30 at 1, increasing all the way,
//
// chosen so that by the clip measure (measure/mutation_distance.hpp) a variant
// differs from its parent by about 0.04 of what unrelated dancers do at power
// 0.1, 0.25 at 0.5 and 0.6 at 1, smoothly in between, for both motion models
// (NEAT.md, "Mutation power", has the measurements). The paper's power scaled
// the weights directly, which made even power 0.1 give a third of a new dancer.
// A polynomial of basic operations, so its bits are the same on every machine.
double weight_step(double power) noexcept;

// Each function takes an optional scope (mutation_scope.hpp): with one, it
// changes only links into nodes in scope, so the outputs left out keep
// computing exactly what they did; without one (nullptr), the whole genome,
// drawing exactly the numbers it always drew.

// Perturbs or replaces every weight as MutationParameters describes, at the
// strength weight_step(parameters.power) (the caller decides whether this
// genome's weights mutate at all).
void mutate_weights(Genome& genome, Random& random, const MutationParameters& parameters,
                    const MutationScope* scope = nullptr);

// Splits a random enabled connection a -> b: it is disabled, and a new hidden
// node n gets a -> n with weight 1 and n -> b with the old weight, so the
// network's behaviour changes as little as possible. False when no connection
// is enabled.
bool add_node(Genome& genome, InnovationHistory& history, Random& random,
              const MutationScope* scope = nullptr);

// Adds a connection between a random pair that has none yet: the source is any
// node, the target any hidden or output node (recurrent links and self-loops
// included unless parameters.allow_recurrent is false). Gives up after
// parameters.add_connection_tries draws of an unusable pair and returns false.
bool add_connection(Genome& genome, InnovationHistory& history, Random& random,
                    const MutationParameters& parameters, const MutationScope* scope = nullptr);

// Flips the enabled flag of one random connection. False when there is none.
bool toggle_enable(Genome& genome, Random& random, const MutationScope* scope = nullptr);

// One full mutation, each part drawn independently with its probability, in
// this order: weights, toggle, add connection, add node (the last so that a new
// node's incoming weight is exactly 1 in the result).
MutationSummary mutate(Genome& genome, InnovationHistory& history, Random& random,
                       const MutationParameters& parameters, const MutationScope* scope = nullptr);

}  // namespace dancevo::neat
