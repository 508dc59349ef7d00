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

// Every byte, retrying after a signal.
bool write_all(const Descriptor& file, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t wrote = ::write(file.get(), contents.data(), contents.size());
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    contents.remove_prefix(static_cast<std::size_t>(wrote));
  }
  return true;
}

// Then fsync: once the rename is done, a power cut leaves the new text, never
// an empty file under the old name.
bool write_all_and_sync(Descriptor& file, std::string_view contents) {
  return write_all(file, contents) && ::fsync(file.get()) == 0 && file.close();
}

// The file that writing `target` must replace: `target` itself, or the file
// its symbolic links lead to (a relative link is read from its own folder).
std::filesystem::path followed_links(const std::filesystem::path& target) {
  constexpr int kMostLinks = 40;  // as the kernel's ELOOP limit
  std::filesystem::path current = target;
  for (int links = 0; links < kMostLinks; ++links) {
    std::error_code error;
    if (!std::filesystem::is_symlink(std::filesystem::symlink_status(current, error))) {
      return current;
    }
    const auto next = std::filesystem::read_symlink(current, error);
    if (error) throw InputError(target, "cannot read the link: " + error.message());
    current = next.is_absolute() ? next : current.parent_path() / next;
  }
  throw InputError(target, "cannot write: too many levels of symbolic links");
}

// A device or a FIFO: what the path is must stay, so the text goes straight
// into it (no fsync: a FIFO or a terminal cannot be synced).
void write_in_place(const std::filesystem::path& target, const std::filesystem::path& file,
                    std::string_view contents) {
  Descriptor out(::open(file.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY));
  if (out.get() < 0) throw InputError(target, std::string("cannot write: ") + std::strerror(errno));
  if (!write_all(out, contents) || !out.close()) {
    throw InputError(target, std::string("writing failed: ") + std::strerror(errno));
  }
}

bool is_special_file(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  return std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
         !std::filesystem::is_directory(status);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target, std::string_view contents) {
  const auto destination = followed_links(target);
  if (is_special_file(destination)) {
    write_in_place(target, destination, contents);
    return;
  }
  const auto temporary = temporary_beside(destination);
  Descriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
  if (file.get() < 0)
    throw InputError(target, std::string("cannot write: ") + std::strerror(errno));
  if (!write_all_and_sync(file, contents)) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(target, "writing failed (disk full?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary, destination, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(target, "cannot replace the file: " + error.message());
  }
}

}  // namespace dancevo
