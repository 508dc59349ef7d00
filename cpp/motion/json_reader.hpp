#pragma once
// Reading a hand-edited JSON document (a channel map, a bone map): every problem
// becomes an InputError naming the file and the exact place
// ("channels[3].min_degrees"), so that whoever edits a map by hand can find the
// mistake. Private to the motion library: only its .cpp files include this
// (nlohmann_json is a private dependency of dancevo_motion).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"

namespace dancevo::motion {

class JsonReader {
 public:
  using json = nlohmann::json;

  explicit JsonReader(std::filesystem::path source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(source_, problem); }

  // The document in `text`; a syntax error fails as "`problem`: " and nlohmann's
  // account of where it is.
  json parse(std::string_view text, const std::string& problem) const {
    try {
      return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& error) {
      fail(problem + ": " + error.what());
    }
  }

  // A field not in `allowed` is a mistake (a typo would otherwise be ignored).
  void only_fields(const json& object, const std::string& where,
                   std::initializer_list<std::string_view> allowed) const {
    for (const auto& [key, value] : object.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(where + ": unknown field \"" + key + "\"");
  }

  const json& field(const json& object, const std::string& where, const char* key) const {
    const auto found = object.find(key);
    if (found == object.end()) fail(where + ": missing field \"" + key + "\"");
    return *found;
  }

  std::string text(const json& object, const std::string& where, const char* key) const {
    const json& value = field(object, where, key);
    if (!value.is_string()) fail(where + "." + key + " must be a string");
    return value.get<std::string>();
  }

  // The field's text, or "" when the field is absent.
  std::string optional_text(const json& object, const std::string& where, const char* key) const {
    if (!object.contains(key)) return {};
    return text(object, where, key);
  }

  // A text field that must not be empty (a name).
  std::string name(const json& object, const std::string& where, const char* key) const {
    std::string value = text(object, where, key);
    if (value.empty()) fail(where + "." + key + " must not be empty");
    return value;
  }

  // `value` as a finite number; `where` is its full place ("channels[3].min_degrees").
  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where + " must be a number");
    const double result = value.get<double>();
    if (!std::isfinite(result)) fail(where + " must be finite");
    return result;
  }

  double number(const json& object, const std::string& where, const char* key) const {
    return number(field(object, where, key), where + "." + key);
  }

  std::array<double, 3> vector3(const json& object, const std::string& where,
                                const char* key) const {
    const json& value = field(object, where, key);
    const std::string here = where + "." + key;
    if (!value.is_array() || value.size() != 3) fail(here + " must be an array of 3 numbers");
    return {number(value[0], here + "[0]"), number(value[1], here + "[1]"),
            number(value[2], here + "[2]")};
  }

  // A required array at the top of the document.
  const json& array(const json& document, const char* key) const {
    const json& value = field(document, "document", key);
    if (!value.is_array()) fail(std::string(key) + " must be an array");
    return value;
  }

 private:
  std::filesystem::path source_;
};

}  // namespace dancevo::motion
