#pragma once
// The one error type that bad input raises anywhere in the core: it always
// names the file (or "<memory>" for bytes handed over directly) and the problem,
// so that the command line and Blender can show it as it is.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace dancevo {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file), problem_(problem) {}

  const std::filesystem::path& file() const noexcept { return file_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
};

}  // namespace dancevo
