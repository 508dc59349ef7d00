#pragma once
// Running another program (aubioonset) and reading what it prints, without a
// shell, so that song paths with spaces or quotes pass through untouched.
#include <optional>
#include <string>
#include <vector>

namespace dancevo::cli {

// The program's standard output, or nothing when it cannot be started or exits
// with a non-zero status.
std::optional<std::string> run_and_capture(const std::vector<std::string>& argv);

// Whether `program` is found on PATH.
bool on_path(const std::string& program);

}  // namespace dancevo::cli
