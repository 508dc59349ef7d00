// Replays the dancer files the fuzzers (tests/fuzz) found trouble with, kept
// in tests/data/fuzz-regressions/dancer/ (the population fuzzer found none):
// each must be refused with an InputError or read, and a dancer read must run
// with every output in [0, 1], as tests/fuzz/fuzz_dancer.cpp checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "formats/dancer_file.hpp"
#include "formats/population_file.hpp"
#include "neat/network.hpp"

namespace dancevo::formats {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regressions(const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(DANCEVO_TEST_DATA) / "fuzz-regressions" / target;
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path());
  }
  return files;
}

void expect_outputs_in_range(const neat::Genome& genome, const fs::path& file) {
  neat::Network network(genome);
  const std::vector<float> inputs(network.input_count(), 1.0f);
  for (int step = 0; step < 3; ++step) {
    network.step(inputs);
    for (const float output : network.outputs()) {
      EXPECT_TRUE(output >= 0.0f && output <= 1.0f) << file << ": output " << output;
    }
  }
}

TEST(FuzzRegressions, DancerFiles) {
  const auto files = regressions("dancer");
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    try {
      const DancerFile dancer = read_dancer_file(file);
      EXPECT_EQ(parse_dancer(format_dancer(dancer)), dancer) << file;
      expect_outputs_in_range(dancer.genome, file);
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), file) << error.what();
    }
  }
}

// Weights of +-1e300 into one node (float's infinity minus infinity) once made
// the sum NaN, and the sigmoid's exp converted NaN to an integer: undefined
// behaviour, and NaN joint angles. The sum now counts as 0.
TEST(FuzzRegressions, InfiniteMinusInfiniteWeightsGiveTheMiddleOutput) {
  const fs::path file =
      fs::path(DANCEVO_TEST_DATA) / "fuzz-regressions" / "dancer" / "inf_minus_inf_weights.json";
  const DancerFile dancer = read_dancer_file(file);
  neat::Network network(dancer.genome);
  network.step(std::vector<float>(network.input_count(), 1.0f));
  ASSERT_EQ(network.outputs().size(), 1u);
  EXPECT_FLOAT_EQ(network.outputs()[0], 0.5f);
}

}  // namespace
}  // namespace dancevo::formats
