#pragma once
// How our files are laid out: keys in the order the format lists them, and
// any object or array that fits on one line (e.g. one connection gene) on one
// line, so files stay readable and diff well without exploding in length.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dancevo::formats {

std::string format_json_document(const nlohmann::ordered_json& document);

// The same layout for a value inside a document being assembled by hand
// (population files write their genome tables straight to text): appends the
// value as if it started at column `indent`.
void append_json(const nlohmann::ordered_json& value, std::size_t indent, std::string& out);

// For such documents: starts the next member of an object or element of an
// array on a new line at `indent` (a comma first unless it is the first one).
void begin_item(bool& first, std::size_t indent, std::string& out);
// Appends "key": (keys of ours are plain ASCII, so no escaping is needed).
void append_key(std::string_view key, std::string& out);

}  // namespace dancevo::formats
