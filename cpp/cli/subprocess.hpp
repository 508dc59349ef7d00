#pragma once
// Running another program (aubioonset) and reading what it prints, without a
// shell, so that song paths with spaces or quotes pass through untouched.
#include <optional>
#include <string>
#include <vector>

namespace dancevo::cli {

struct ProcessResult {
  int exit_code = -1;  // -1 when it could not be started or did not exit normally
  std::string output;  // standard output, and standard error when merged
};

// Runs `argv` (the program looked up on PATH) and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv, bool merge_stderr = false);

// The program's standard output, or nothing when it cannot be started or exits
// with a non-zero status.
std::optional<std::string> run_and_capture(const std::vector<std::string>& argv);

// Whether `program` is found on PATH.
bool on_path(const std::string& program);

}  // namespace dancevo::cli
