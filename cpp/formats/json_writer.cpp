#include "formats/json_writer.hpp"

#include <algorithm>

namespace dancevo::formats {

namespace {

constexpr std::size_t kLineWidth = 100;

// The length of value.dump(), or some length beyond `budget` as soon as it is
// clear the value will not fit: dumping every level whole would cost as many
// passes over the document as it is deep.
std::size_t compact_length(const nlohmann::ordered_json& value, std::size_t budget) {
  if (!value.is_structured()) return value.dump().size();
  std::size_t length = 2;  // the brackets
  for (auto it = value.begin(); it != value.end() && length <= budget; ++it) {
    if (it != value.begin()) ++length;  // the comma
    if (value.is_object()) length += nlohmann::ordered_json(it.key()).dump().size() + 1;
    if (length <= budget) length += compact_length(*it, budget - length);
  }
  return length;
}

void write(const nlohmann::ordered_json& value, std::size_t indent, std::string& out) {
  if (!value.is_structured() || value.empty() ||
      compact_length(value, kLineWidth - std::min(indent, kLineWidth)) + indent <= kLineWidth) {
    out += value.dump();
    return;
  }
  const bool object = value.is_object();
  out.push_back(object ? '{' : '[');
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out.push_back(',');
    first = false;
    out.push_back('\n');
    out.append(indent + 2, ' ');
    if (object) {
      out.append(nlohmann::ordered_json(it.key()).dump());
      out.append(": ");
    }
    write(*it, indent + 2, out);
  }
  out.push_back('\n');
  out.append(indent, ' ');
  out.push_back(object ? '}' : ']');
}

}  // namespace

void append_json(const nlohmann::ordered_json& value, std::size_t indent, std::string& out) {
  write(value, indent, out);
}

void begin_item(bool& first, std::size_t indent, std::string& out) {
  if (!first) out.push_back(',');
  first = false;
  out.push_back('\n');
  out.append(indent, ' ');
}

void append_key(std::string_view key, std::string& out) {
  out.push_back('"');
  out.append(key);
  out.append("\": ");
}

std::string format_json_document(const nlohmann::ordered_json& document) {
  std::string out;
  write(document, 0, out);
  out += "\n";
  return out;
}

}  // namespace dancevo::formats
