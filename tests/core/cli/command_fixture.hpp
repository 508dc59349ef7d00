#pragma once
// What every test of the dancevo command needs: a fresh folder of its own, the
// command run as a separate process (stderr merged), and files read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/subprocess.hpp"

namespace dancevo::cli {

inline const std::filesystem::path kTestData = DANCEVO_TEST_DATA;
inline const std::filesystem::path kSamples = kTestData / ".." / ".." / "samples";

class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("dancevo_" + std::string(test->test_suite_name()) + "_" + test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static ProcessResult dancevo(std::vector<std::string> args) {
    args.insert(args.begin(), DANCEVO_BINARY);
    return run_process(args, /*merge_stderr=*/true);
  }
  static std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

}  // namespace dancevo::cli
