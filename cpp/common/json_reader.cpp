#include "common/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "common/errors.hpp"

namespace dancevo {

namespace {

struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

TextPosition position_of(std::string_view text, std::size_t byte) {
  TextPosition position;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else {
      ++position.column;
    }
  }
  return position;
}

std::string at(const TextPosition& p) {
  return "line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
}

// nlohmann's message without its "[json.exception...] parse error at line L,
// column C:" prefix.
std::string reason_of(const std::exception& error) {
  std::string reason = error.what();
  const auto column = reason.find("column ");
  const auto colon = reason.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? reason : reason.substr(colon + 2);
}

// Where in the document a parse error happened, as a path such as
// "generations[2].dancers[1].genome.connections.rows[17][2]". Only run after a
// failed parse (a second pass over the text), so the fast path stays as it is.
class ErrorPlaceFinder : public nlohmann::json::json_sax_t {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    frames_.push_back({false, 0, {}});
    return true;
  }
  bool key(string_t& key) override {
    frames_.back().key = key;
    return true;
  }
  bool end_object() override { return end(); }
  bool start_array(std::size_t) override {
    frames_.push_back({true, 0, {}});
    return true;
  }
  bool end_array() override { return end(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception&) override {
    for (const auto& frame : frames_) {
      if (frame.array) {
        path_.append("[").append(std::to_string(frame.next_index)).append("]");
      } else {
        if (!path_.empty()) path_.push_back('.');
        path_.append(frame.key);
      }
    }
    return false;
  }

  const std::string& path() const noexcept { return path_; }

 private:
  struct Frame {
    bool array;
    std::size_t next_index;
    std::string key;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next_index;
    return true;
  }
  bool end() {
    frames_.pop_back();
    return value();
  }
  std::vector<Frame> frames_;
  std::string path_;
};

std::string error_place(std::string_view text) {
  ErrorPlaceFinder finder;
  nlohmann::json::sax_parse(text.begin(), text.end(), &finder);
  return finder.path().empty() ? std::string() : finder.path() + ": ";
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::filesystem::path& file,
                          std::string_view not_json) {
  // JSON allows an object to repeat a key and nlohmann keeps the last one; a
  // file that says two things is refused instead.
  std::vector<std::set<std::string>> keys_per_open_object;
  std::optional<std::string> duplicate;
  const nlohmann::json::parser_callback_t check_keys = [&](int, nlohmann::json::parse_event_t event,
                                                           nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys_per_open_object.emplace_back();
    if (event == Event::object_end) keys_per_open_object.pop_back();
    if (event == Event::key && !keys_per_open_object.empty() &&
        !keys_per_open_object.back().insert(parsed.get<std::string>()).second && !duplicate) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text.begin(), text.end(), check_keys);
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann reports the byte where it stopped; lines and columns are counted
    // here so that the message does not depend on the library's wording.
    const auto position = position_of(text, error.byte == 0 ? 0 : error.byte - 1);
    throw InputError(file, std::string(not_json) + " (" + at(position) + "): " + reason_of(error));
  } catch (const nlohmann::json::out_of_range& error) {
    // The only range error while parsing: a number beyond double, e.g. 1e999.
    std::string reason = error.what();
    std::string literal;
    if (const auto quote = reason.find('\''); quote != std::string::npos) {
      literal = reason.substr(quote + 1, reason.rfind('\'') - quote - 1);
    }
    const auto found = literal.empty() ? std::string_view::npos : text.find(literal);
    throw InputError(
        file, error_place(text) + "the number " + literal +
                  (found == std::string_view::npos ? std::string()
                                                   : " (" + at(position_of(text, found)) + ")") +
                  " is too large: numbers must be finite");
  }
  if (duplicate)
    throw InputError(file, "the key \"" + *duplicate + "\" appears twice in one object");
  return document;
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file, "reading failed");
  return std::move(text).str();
}

void JsonReader::fail(const std::string& problem) const {
  throw InputError(*file_, (path_.empty() ? std::string() : path_ + ": ") + problem);
}

void JsonReader::fail_rule(const std::string& rule) const {
  if (path_.empty() || wording_ == JsonWording::labelled) fail(rule);
  throw InputError(*file_, path_ + " " + rule);
}

std::string JsonReader::type_name() const {
  const auto& v = *value_;
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "true/false";
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  return "an object";
}

const nlohmann::json& JsonReader::object() const {
  if (!value_->is_object()) fail_rule("must be an object, not " + type_name());
  return *value_;
}

JsonReader JsonReader::field(std::string_view key) const {
  const auto& o = object();
  const auto found = o.find(key);
  if (found == o.end()) fail("missing field \"" + std::string(key) + "\"");
  return JsonReader(*found, *file_,
                    path_.empty() ? std::string(key) : path_ + "." + std::string(key), wording_);
}

std::optional<JsonReader> JsonReader::optional_field(std::string_view key) const {
  if (!has_field(key)) return std::nullopt;
  return field(key);
}

bool JsonReader::has_field(std::string_view key) const {
  const auto& o = object();
  return o.find(key) != o.end();
}

void JsonReader::only_fields(std::initializer_list<std::string_view> allowed) const {
  for (const auto& [key, value] : object().items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail("unknown field \"" + key + "\"");
}

JsonReader JsonReader::noted(std::string_view note) const {
  return JsonReader(*value_, *file_, path_ + " (" + std::string(note) + ")", wording_);
}

std::size_t JsonReader::array_size() const {
  if (!value_->is_array()) fail_rule("must be an array, not " + type_name());
  return value_->size();
}

JsonReader JsonReader::element(std::size_t index) const {
  if (index >= array_size()) fail("has no element " + std::to_string(index));
  return JsonReader((*value_)[index], *file_, path_ + "[" + std::to_string(index) + "]", wording_);
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail_rule("must be a string, not " + type_name());
  return value_->get<std::string>();
}

std::string JsonReader::non_empty_string() const {
  std::string text = string();
  if (text.empty()) fail_rule("must not be empty");
  return text;
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) fail_rule("must be true or false, not " + type_name());
  return value_->get<bool>();
}

double JsonReader::finite_number() const {
  if (!value_->is_number()) fail_rule("must be a number, not " + type_name());
  const double value = value_->get<double>();
  if (!std::isfinite(value)) fail_rule("must be a finite number (it is infinite or NaN)");
  return value;
}

std::uint64_t JsonReader::unsigned_integer(std::uint64_t max) const {
  if (!value_->is_number_integer() ||
      (value_->is_number_integer() && !value_->is_number_unsigned() &&
       value_->get<std::int64_t>() < 0)) {
    fail_rule("must be a whole number >= 0, not " +
              (value_->is_number() ? std::string("the number ") + value_->dump() : type_name()));
  }
  const auto value = value_->get<std::uint64_t>();
  if (value > max) fail_rule("must be at most " + std::to_string(max));
  return value;
}

std::uint64_t JsonReader::hex_word() const {
  const std::string text = string();
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
    fail_rule("must be 16 hexadecimal digits");
  }
  return std::stoull(text, nullptr, 16);
}

}  // namespace dancevo
