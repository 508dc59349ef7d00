// write_file_atomically: the new text arrives whole or not at all, and a
// failure midway leaves the old file exactly as it was, with no temporary
// left behind.
#include "common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "common/errors.hpp"

namespace dancevo {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dancevo-atomic-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }

  fs::path dir_;
};

TEST_F(AtomicFile, WritesANewFileAndReplacesAnOldOneLeavingNoTemporary) {
  const fs::path target = dir_ / "dancer.json";
  write_file_atomically(target, "first");
  EXPECT_EQ(read(target), "first");
  write_file_atomically(target, "second, longer than the first");
  EXPECT_EQ(read(target), "second, longer than the first");
  EXPECT_EQ(files_in_dir(), 1u);
}

// A write that fails midway, as on a full disk: the kernel refuses every byte
// past a file-size limit (RLIMIT_FSIZE applies to root too, unlike a
// read-only folder).
TEST_F(AtomicFile, AWriteFailingMidwayLeavesTheOldFileIntact) {
  const fs::path target = dir_ / "population.json";
  write_file_atomically(target, "the old population");

  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string problem;
  try {
    write_file_atomically(target, std::string(1 << 20, 'x'));
  } catch (const InputError& error) {
    problem = error.what();
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_EQ(problem, target.string() + ": writing failed (disk full?)");
  EXPECT_EQ(read(target), "the old population");
  EXPECT_EQ(files_in_dir(), 1u) << "the temporary was left behind";
}

TEST_F(AtomicFile, AFolderThatDoesNotExistIsAnInputErrorAndCreatesNothing) {
  const fs::path target = dir_ / "no such folder" / "dancer.json";
  try {
    write_file_atomically(target, "text");
    FAIL() << "the write succeeded";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), target);
    EXPECT_EQ(error.problem(), "cannot write: No such file or directory");
  }
  EXPECT_EQ(files_in_dir(), 0u);
}

// The rename is refused (a folder stands where the file would go): the
// folder and what it holds stay, and the temporary is removed.
TEST_F(AtomicFile, ARefusedRenameLeavesTheTargetAndNoTemporary) {
  const fs::path target = dir_ / "taken";
  fs::create_directory(target);
  write_file_atomically(target / "inside", "kept");
  try {
    write_file_atomically(target, "text");
    FAIL() << "the write succeeded";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), target);
    EXPECT_EQ(error.problem().rfind("cannot replace the file: ", 0), 0u) << error.what();
  }
  EXPECT_EQ(read(target / "inside"), "kept");
  EXPECT_EQ(files_in_dir(), 1u) << "the temporary was left behind";
}

// Writing must not replace what the path is. A FIFO (a pipeline's output)
// receives the text and stays a FIFO; nothing is created beside it.
TEST_F(AtomicFile, AFifoIsWrittenInPlaceAndStaysAFifo) {
  const fs::path fifo = dir_ / "pulses.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read(fifo); });  // opening blocks until the writer comes
  write_file_atomically(fifo, "time,bass\n0,0.5\n");
  reader.join();
  EXPECT_EQ(received, "time,bass\n0,0.5\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(files_in_dir(), 1u);
}

// A symbolic link stays a link, and the file it points at gets the new text
// (through a temporary beside that file: atomic there too).
TEST_F(AtomicFile, ASymlinkStaysALinkAndItsTargetIsReplaced) {
  fs::create_directory(dir_ / "store");
  fs::create_directory(dir_ / "job");
  const fs::path real = dir_ / "store" / "dancer.json";
  write_file_atomically(real, "old");
  const fs::path link = dir_ / "job" / "dancer.json";
  fs::create_symlink("../store/dancer.json", link);  // relative: read from the link's folder
  write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(fs::read_symlink(link), "../store/dancer.json");
  EXPECT_EQ(read(real), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "store"), {}), 1) << "a temporary was left";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "job"), {}), 1) << "a temporary was left";
}

TEST_F(AtomicFile, AChainOfLinksIsFollowedAndADanglingLinkGetsItsFile) {
  const fs::path real = dir_ / "real.csv";
  fs::create_symlink(real, dir_ / "first");  // absolute, to a file that does not exist yet
  fs::create_symlink("first", dir_ / "second");
  write_file_atomically(dir_ / "second", "made through two links");
  EXPECT_EQ(read(real), "made through two links");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "first")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "second")));
  EXPECT_EQ(files_in_dir(), 3u);
}

TEST_F(AtomicFile, ALoopOfLinksIsAnInputErrorAndChangesNothing) {
  fs::create_symlink("b", dir_ / "a");
  fs::create_symlink("a", dir_ / "b");
  try {
    write_file_atomically(dir_ / "a", "text");
    FAIL() << "the write succeeded";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), dir_ / "a");
    EXPECT_EQ(error.problem(), "cannot write: too many levels of symbolic links");
  }
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "a")));
  EXPECT_EQ(files_in_dir(), 2u);
}

// Root may replace /dev/null; a rename would turn it into a regular file that
// breaks every other program on the machine. Only meaningful as root.
TEST_F(AtomicFile, DevNullStaysACharacterDevice) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root could replace /dev/null";
  write_file_atomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
  for (const auto& entry : fs::directory_iterator("/dev")) {
    EXPECT_NE(entry.path().filename().string().rfind("null.tmp-", 0), 0u) << entry.path();
  }
}

}  // namespace
}  // namespace dancevo
