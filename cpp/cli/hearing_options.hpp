#pragma once
// The hearing options shared by every command that listens to a song:
// --preset picks the base, and --bands/--alpha/--beta/--gamma/--history override it.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "audio/hearing_params.hpp"

namespace dancevo::cli {

struct HearingOptions {
  std::string preset = "musical";
  std::optional<std::string> bands;
  std::optional<double> alpha, beta, gamma;
  std::optional<std::size_t> history;

  void add_to(CLI::App& command);
  // Throws std::invalid_argument for an unknown preset or a value out of range.
  audio::HearingParams resolve() const;
};

}  // namespace dancevo::cli
