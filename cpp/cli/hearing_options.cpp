#include "cli/hearing_options.hpp"

namespace dancevo::cli {

void HearingOptions::add_to(CLI::App& command) {
  command
      .add_option("--preset", preset, "How to hear the song: paper (the paper exactly) or musical")
      ->capture_default_str();
  command.add_option("--bands", bands, "Band layout, overriding the preset: paper or log");
  command.add_option("--alpha", alpha, "a, the sigmoid's steepness, overriding the preset");
  command.add_option("--beta", beta, "b, the sigmoid's midpoint, overriding the preset");
  command.add_option("--gamma", gamma, "g, the decay per step (0 gives the raw f(x))");
  command.add_option("--history", history, "Windows in the running mean (43 = 1 s)");
}

audio::HearingParams HearingOptions::resolve() const {
  audio::HearingParams params = audio::preset_by_name(preset);
  if (bands) params.bands = audio::band_layout_from_string(*bands);
  if (alpha) params.alpha = *alpha;
  if (beta) params.beta = *beta;
  if (gamma) params.gamma = *gamma;
  if (history) params.history = *history;
  audio::validate(params);
  return params;
}

}  // namespace dancevo::cli
