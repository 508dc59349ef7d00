#include "formats/parameters_json.hpp"

#include <string>
#include <type_traits>

namespace dancevo::formats {

nlohmann::ordered_json parameters_to_json(const neat::NeatParameters& parameters) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  neat::for_each_parameter(parameters, [&](const neat::ParameterField& field, const auto& value) {
    auto& object = field.group.empty() ? json : json[std::string(field.group)];
    object[std::string(field.name)] = value;
  });
  return json;
}

neat::NeatParameters parameters_from_json(const JsonReader& reader) {
  neat::NeatParameters parameters;
  neat::for_each_parameter(parameters, [&](const neat::ParameterField& field, auto& value) {
    const JsonReader in = field.group.empty() ? reader.field(field.name)
                                              : reader.field(field.group).field(field.name);
    using Value = std::remove_reference_t<decltype(value)>;
    if constexpr (std::is_same_v<Value, double>) {
      value = in.finite_number();
    } else if constexpr (std::is_same_v<Value, bool>) {
      value = in.boolean();
    } else {
      value = static_cast<Value>(in.unsigned_integer(field.max));
    }
  });
  if (const auto problem = neat::find_parameters_problem(parameters)) reader.fail(*problem);
  return parameters;
}

}  // namespace dancevo::formats
