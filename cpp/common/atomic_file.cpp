#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <string>
#include <system_error>
#include <utility>

#include "common/errors.hpp"

namespace dancevo {

namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  // A random suffix keeps two writers of the same file from sharing a temporary.
  std::random_device entropy;
  auto name = target.filename().string() + ".tmp-" + std::to_string(entropy());
  return target.parent_path() / name;
}

// The temporary's descriptor, closed on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const noexcept { return fd_; }
  bool close() noexcept { return ::close(std::exchange(fd_, -1)) == 0; }

 private:
  int fd_;
};

// Every byte, then fsync: once the rename is done, a power cut leaves the new
// text, never an empty file under the old name.
bool write_all_and_sync(Descriptor& file, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t wrote = ::write(file.get(), contents.data(), contents.size());
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    contents.remove_prefix(static_cast<std::size_t>(wrote));
  }
  return ::fsync(file.get()) == 0 && file.close();
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
  const auto temporary = temporary_beside(target);
  Descriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
  if (file.get() < 0)
    throw InputError(target, std::string("cannot write: ") + std::strerror(errno));
  if (!write_all_and_sync(file, contents)) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(target, "writing failed (disk full?)");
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
