#pragma once
// How our files are laid out: keys in the order the format lists them, and
// any object or array that fits on one line (e.g. one connection gene) on one
// line, so files stay readable and diff well without exploding in length.
#include <string>

#include <nlohmann/json.hpp>

namespace dancevo::neat {

std::string format_json_document(const nlohmann::ordered_json& document);

}  // namespace dancevo::neat
