#include "audio/hearing_params.hpp"

#include <cmath>
#include <stdexcept>

namespace dancevo::audio {

HearingParams paper_preset() { return HearingParams{}; }

HearingParams musical_preset() {
  HearingParams p;
  p.preset = "musical";
  p.bands = BandLayout::log;
  p.window = Window::hann;
  p.novelty = Novelty::log_flux;
  p.alpha = 1.0;  // per dB
  p.beta = 3.0;   // dB above the band's mean level over the last second
  p.gamma = 0.5;  // halves each step: a hit fades in about 0.1 s, so 8th notes stay apart
  p.history = 43;
  p.quiet_below_db = 50;
  return p;
}

HearingParams preset_by_name(const std::string& name) {
  if (name == "paper") return paper_preset();
  if (name == "musical") return musical_preset();
  throw std::invalid_argument("unknown hearing preset '" + name + "' (choose paper or musical)");
}

std::string to_string(Novelty novelty) {
  return novelty == Novelty::energy_ratio ? "energy_ratio" : "log_flux";
}

Novelty novelty_from_string(const std::string& name) {
  if (name == "energy_ratio") return Novelty::energy_ratio;
  if (name == "log_flux") return Novelty::log_flux;
  throw std::invalid_argument("unknown novelty '" + name + "' (choose energy_ratio or log_flux)");
}

std::string to_string(Window window) { return window == Window::hann ? "hann" : "rectangular"; }

Window window_from_string(const std::string& name) {
  if (name == "rectangular") return Window::rectangular;
  if (name == "hann") return Window::hann;
  throw std::invalid_argument("unknown window '" + name + "' (choose rectangular or hann)");
}

void validate(const HearingParams& p) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(p.alpha) && p.alpha > 0 && p.alpha <= 100,
          "alpha (a) must be a number in (0, 100]");
  require(std::isfinite(p.beta) && p.beta >= -100 && p.beta <= 100,
          "beta (b) must be a number in [-100, 100]");
  require(std::isfinite(p.gamma) && p.gamma >= 0 && p.gamma < 1,
          "gamma (g) must be a number in [0, 1)");
  require(std::isfinite(p.quiet_below_db) && p.quiet_below_db >= 0 && p.quiet_below_db <= 200,
          "quiet_below_db must be 0 (off) to 200 dB");
  require(p.history >= 1 && p.history <= 4096, "history must be 1 to 4096 windows");
}

}  // namespace dancevo::audio
