// What an output path is stays what it is: the command writes a device or a
// FIFO in place and writes through a symbolic link onto its target (the core's
// writer, cpp/common/atomic_file.cpp, seen from a pipeline).
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "command_fixture.hpp"

namespace dancevo::cli {
namespace {

namespace fs = std::filesystem;

class OutputPaths : public CommandTest {
 protected:
  static std::string song() { return (kSamples / "demo_dnb.wav").string(); }
};

// `dancevo pulses SONG --csv /dev/null`, a common way to time the command, once
// turned root's /dev/null into a 313 KB regular file.
TEST_F(OutputPaths, CsvToDevNullLeavesACharacterDevice) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root could replace /dev/null";
  const auto run = dancevo({"pulses", song(), "--csv", "/dev/null", "--from", "1", "--to", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
}

TEST_F(OutputPaths, CsvIntoAFifoReachesItsReader) {
  const auto fifo = dir_ / "pulses.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  const auto run = dancevo({"pulses", song(), "--csv", fifo.string(), "--from", "1", "--to", "2"});
  reader.join();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(received.rfind("time,dc,band01,", 0), 0u) << received.substr(0, 80);
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST_F(OutputPaths, PngThroughASymlinkReplacesTheLinksTarget) {
  const auto real = dir_ / "figure-real.png";
  std::ofstream(real) << "old";
  const auto link = dir_ / "figure.png";
  fs::create_symlink(real.filename(), link);
  const auto run = dancevo({"pulses", song(), "--png", link.string(), "--from", "1", "--to", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read(real).substr(1, 3), "PNG");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 2) << "a temporary was left";
}

}  // namespace
}  // namespace dancevo::cli
