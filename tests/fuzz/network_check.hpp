#pragma once
// What every fuzzer that reads a dancer checks next: its network builds and a
// few steps keep every output in [0, 1]. A failure aborts, which libFuzzer
// reports as a crash with the input that caused it.
#include <cstdlib>
#include <vector>

#include "neat/genome.hpp"
#include "neat/network.hpp"

namespace dancevo::fuzz {

inline void check_network(const neat::Genome& genome, int steps) {
  neat::Network network(genome);  // a dancer that was read must build
  const std::vector<float> inputs(network.input_count(), 1.0f);
  for (int step = 0; step < steps; ++step) {
    network.step(inputs);
    for (const float output : network.outputs()) {
      if (!(output >= 0.0f && output <= 1.0f)) std::abort();  // also catches NaN
    }
  }
}

}  // namespace dancevo::fuzz
