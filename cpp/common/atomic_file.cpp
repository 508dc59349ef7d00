#include "common/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "common/errors.hpp"

namespace dancevo {

namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  // A random suffix keeps two writers of the same file from sharing a temporary.
  std::random_device entropy;
  auto name = target.filename().string() + ".tmp-" + std::to_string(entropy());
  return target.parent_path() / name;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
  const auto temporary = temporary_beside(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target, std::string("cannot write: ") + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw InputError(target, "writing failed (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(target, "cannot replace the file: " + error.message());
  }
}

}  // namespace dancevo
