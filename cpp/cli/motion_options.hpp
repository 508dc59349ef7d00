#pragma once
// The motion options of the commands that choose how dancers move: --motion
// picks the model (its default parameters) and --grounding overrides whether
// the feet are put on the floor (on for musical, off for paper by default).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "motion/motion_model.hpp"

namespace dancevo::cli {

struct MotionOptions {
  std::optional<std::string> model;      // "paper" or "musical"
  std::optional<std::string> grounding;  // "on" or "off"

  // `model_help` says what happens without --motion.
  void add_to(CLI::App& command, const std::string& model_help);
  bool given() const noexcept { return model.has_value() || grounding.has_value(); }
  // The motion asked for, starting from `fallback` where an option is absent.
  // Throws std::invalid_argument for an unknown model.
  motion::Motion resolve(const motion::Motion& fallback = motion::default_motion()) const;
};

}  // namespace dancevo::cli
