#pragma once
// Reading untrusted JSON with errors that say where and what: every value is
// reached through a JsonReader that knows its file and its place inside the
// document ("generations[2].dancers[4].genome.connections[17].weight"), and
// every failure is a dancevo::InputError "file: place: problem". Dancer and
// population files (cpp/formats) and the maps people write by hand (channel
// maps and bone maps, cpp/motion) all read through it. Values are only ever
// read as data; nothing in a file is executed.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dancevo {

// Parses text as JSON. InputError "`not_json` (line L, column C): reason" for
// text that is not JSON, and an error naming the place for a number beyond a
// double (1e999) or a key an object repeats (JSON allows it; a file that says
// two things is refused).
nlohmann::json parse_json(std::string_view text, const std::filesystem::path& file,
                          std::string_view not_json = "not JSON");

// Reads a whole file, InputError when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

// How a broken rule about a value reads. Our data files label the place
// ("genome.connections[3].weight: must be a number, not a string"); the maps
// people edit by hand read as sentences ("channels[3].min_degrees must be a
// number, not a string"). Other problems read "place: problem" in both.
enum class JsonWording { labelled, sentences };

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, const std::filesystem::path& file, std::string path = "",
             JsonWording wording = JsonWording::labelled)
      : value_(&value), file_(&file), path_(std::move(path)), wording_(wording) {}

  const nlohmann::json& json() const noexcept { return *value_; }
  const std::string& path() const noexcept { return path_; }
  const std::filesystem::path& file() const noexcept { return *file_; }

  // A member of an object: "missing field" when absent.
  JsonReader field(std::string_view key) const;
  std::optional<JsonReader> optional_field(std::string_view key) const;
  bool has_field(std::string_view key) const;
  // Refuses a member whose key is not in `allowed` ("unknown field"): in a file
  // edited by hand a misspelt key would otherwise be ignored.
  void only_fields(std::initializer_list<std::string_view> allowed) const;
  // An element of an array.
  std::size_t array_size() const;
  JsonReader element(std::size_t index) const;
  // The same value with a note after its place, for the places inside it:
  // "channels[4] (\"spine.roll\").sign".
  JsonReader noted(std::string_view note) const;

  const nlohmann::json& object() const;  // must be an object
  std::string string() const;
  std::string non_empty_string() const;
  bool boolean() const;
  double finite_number() const;  // rejects infinite values such as 1e999
  std::uint64_t unsigned_integer(std::uint64_t max = UINT64_MAX) const;
  // A string of 16 hex digits, for 64-bit words that JSON numbers cannot carry
  // exactly in every reader.
  std::uint64_t hex_word() const;

  // Throws InputError "place: problem" (just the problem at the top).
  [[noreturn]] void fail(const std::string& problem) const;
  // Throws InputError for a rule the value breaks ("must be ..."), worded as
  // this reader's JsonWording says.
  [[noreturn]] void fail_rule(const std::string& rule) const;

 private:
  std::string type_name() const;
  const nlohmann::json* value_;
  const std::filesystem::path* file_;
  std::string path_;
  JsonWording wording_;
};

}  // namespace dancevo
