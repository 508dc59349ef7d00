#include "cli/motion_options.hpp"

#include <stdexcept>

namespace dancevo::cli {

void MotionOptions::add_to(CLI::App& command, const std::string& model_help) {
  command
      .add_option("--motion", model, "How the dancers move: musical or paper (" + model_help + ")")
      ->check(CLI::IsMember({"musical", "paper"}));
  command
      .add_option("--grounding", grounding,
                  "Feet on the floor: on or off (default: on for musical, off for paper)")
      ->check(CLI::IsMember({"on", "off"}));
}

motion::Motion MotionOptions::resolve(const motion::Motion& fallback) const {
  motion::Motion motion = fallback;
  if (model) {
    const auto parsed = motion::motion_model_from_name(*model);
    if (!parsed)
      throw std::invalid_argument("unknown --motion '" + *model + "' (musical or paper)");
    motion = motion::motion_with_defaults(*parsed);
  }
  if (grounding) motion.grounded = *grounding == "on";
  return motion;
}

}  // namespace dancevo::cli
