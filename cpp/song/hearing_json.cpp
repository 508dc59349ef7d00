#include "song/hearing_json.hpp"

#include <stdexcept>
#include <string>

#include "common/errors.hpp"

namespace dancevo::song {

nlohmann::json hearing_to_json(const audio::HearingParams& p) {
  return {{"preset", p.preset},
          {"bands", audio::to_string(p.bands)},
          {"window", audio::to_string(p.window)},
          {"novelty", audio::to_string(p.novelty)},
          {"alpha", p.alpha},
          {"beta", p.beta},
          {"gamma", p.gamma},
          {"history", p.history},
          {"quiet_below_db", p.quiet_below_db}};
}

audio::HearingParams hearing_from_json(const nlohmann::json& object,
                                       const std::filesystem::path& file) {
  const auto problem = [&](const std::string& what) { return InputError(file, "hearing: " + what); };
  if (!object.is_object()) throw problem("must be an object");
  try {
    const std::string preset = object.value("preset", std::string("paper"));
    audio::HearingParams p = audio::preset_by_name(preset);
    if (object.contains("bands")) p.bands = audio::band_layout_from_string(object.at("bands").get<std::string>());
    if (object.contains("window")) p.window = audio::window_from_string(object.at("window").get<std::string>());
    if (object.contains("novelty")) p.novelty = audio::novelty_from_string(object.at("novelty").get<std::string>());
    if (object.contains("alpha")) p.alpha = object.at("alpha").get<double>();
    if (object.contains("beta")) p.beta = object.at("beta").get<double>();
    if (object.contains("gamma")) p.gamma = object.at("gamma").get<double>();
    if (object.contains("history")) p.history = object.at("history").get<std::size_t>();
    if (object.contains("quiet_below_db")) p.quiet_below_db = object.at("quiet_below_db").get<double>();
    audio::validate(p);
    return p;
  } catch (const nlohmann::json::exception& error) {
    throw problem(std::string("a field has the wrong type (") + error.what() + ")");
  } catch (const std::invalid_argument& error) {
    throw problem(error.what());
  }
}

}  // namespace dancevo::song
