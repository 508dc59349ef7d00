// write_file_atomically: the new text arrives whole or not at all, and a
// failure midway leaves the old file exactly as it was, with no temporary
// left behind.
#include "common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace dancevo
