#pragma once
// Reading untrusted JSON with errors that say where and what: every value is
// reached through a JsonReader that knows its file and its path inside the
// document ("generations[2].dancers[4].genome.connections[17].weight"), and
// every failure is a dancevo::InputError "file: path: problem".
// Values are only ever read as data; nothing in a file is executed.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dancevo {

// Parses text as JSON; InputError "not JSON (line L, column C): ..." otherwise.
nlohmann::json parse_json(std::string_view text, const std::filesystem::path& file);

// Reads a whole file, InputError when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, const std::filesystem::path& file, std::string path = "")
      : value_(&value), file_(&file), path_(std::move(path)) {}

  const nlohmann::json& json() const noexcept { return *value_; }
  const std::string& path() const noexcept { return path_; }
  const std::filesystem::path& file() const noexcept { return *file_; }

  // A member of an object: "missing field" when absent.
  JsonReader field(std::string_view key) const;
  std::optional<JsonReader> optional_field(std::string_view key) const;
  // An element of an array.
  std::size_t array_size() const;
  JsonReader element(std::size_t index) const;

  const nlohmann::json& object() const;  // must be an object
  std::string string() const;
  bool boolean() const;
  double finite_number() const;  // rejects infinite values such as 1e999
  std::uint64_t unsigned_integer(std::uint64_t max = UINT64_MAX) const;
  // A string of 16 hex digits, for 64-bit words that JSON numbers cannot carry
  // exactly in every reader.
  std::uint64_t hex_word() const;

  // Throws InputError naming this place.
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  std::string type_name() const;
  const nlohmann::json* value_;
  const std::filesystem::path* file_;
  std::string path_;
};

}  // namespace dancevo
