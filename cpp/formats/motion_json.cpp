#include "formats/motion_json.hpp"

#include <string>

namespace dancevo::formats {

nlohmann::ordered_json motion_to_json(const motion::Motion& motion) {
  nlohmann::ordered_json json = {{"model", std::string(motion::motion_model_name(motion.model))},
                                 {"grounded", motion.grounded}};
  if (motion.model == motion::MotionModel::musical) {
    nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
    for (const auto& field : motion::musical_parameter_fields())
      parameters[field.name] = motion.musical.*field.member;
    json["musical"] = std::move(parameters);
  }
  return json;
}

motion::Motion motion_from_json(const JsonReader& reader) {
  motion::Motion motion;
  const JsonReader model = reader.field("model");
  const std::string name = model.string();
  const auto parsed = motion::motion_model_from_name(name);
  if (!parsed) model.fail("unknown motion model \"" + name + "\" (paper or musical)");
  motion.model = *parsed;
  motion.grounded = reader.field("grounded").boolean();
  if (motion.model == motion::MotionModel::musical) {
    const JsonReader parameters = reader.field("musical");
    for (const auto& field : motion::musical_parameter_fields())
      motion.musical.*field.member = parameters.field(field.name).finite_number();
    if (const auto problem = motion::find_musical_problem(motion.musical))
      parameters.fail(*problem);
  }
  return motion;
}

}  // namespace dancevo::formats
