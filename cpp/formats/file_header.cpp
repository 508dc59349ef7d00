#include "formats/file_header.hpp"

#include <stdexcept>
#include <string>

#include "formats/input_kinds.hpp"

namespace dancevo::formats {

int check_format(const JsonReader& root, std::string_view format, int newest_version) {
  root.object();
  const std::string found = root.field("format").string();
  if (found != format) {
    root.field("format").fail("is \"" + found + "\", expected \"" + std::string(format) + "\"");
  }
  const JsonReader version = root.field("version");
  const auto number = version.unsigned_integer(1u << 30);
  if (number < 1) version.fail("must be 1 or more");
  if (number > static_cast<std::uint64_t>(newest_version)) {
    version.fail("version " + std::to_string(number) +
                 " is newer than this program supports (up to " + std::to_string(newest_version) +
                 "); please update Dance Evolution");
  }
  return static_cast<int>(number);
}

InputsHeader read_inputs(const JsonReader& root) {
  const JsonReader inputs = root.field("inputs");
  const JsonReader kind_field = inputs.field("kind");
  const std::string name = kind_field.string();
  const auto kind = input_kind_from_name(name);
  if (!kind) kind_field.fail("unknown input kind \"" + name + "\" (audio or midi)");
  const JsonReader count_field = inputs.field("count");
  const auto count = static_cast<std::size_t>(count_field.unsigned_integer(1u << 20));
  if (count != standard_input_count(*kind)) {
    count_field.fail("wrong input count " + std::to_string(count) + ": " + name + " dancers have " +
                     std::to_string(standard_input_count(*kind)) + " inputs");
  }
  return {*kind, count};
}

nlohmann::ordered_json inputs_to_json(InputKind kind, std::size_t count) {
  return {{"kind", input_kind_name(kind)}, {"count", count}};
}

nlohmann::json opaque_object(const nlohmann::json& value, const char* name) {
  if (value.is_null()) return nlohmann::json::object();
  if (!value.is_object()) throw std::invalid_argument(std::string(name) + " must be a JSON object");
  return value;
}

}  // namespace dancevo::formats
