#pragma once
// A matrix as CSV: a header (`time` then one column per name), one row per step.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace dancevo::cli {

template <typename Value>
struct CsvTable {
  std::vector<std::string> names;  // columns after `time`
  std::span<const Value> values;   // rows x names.size()
  double row_seconds = 0;          // time of row r is r * row_seconds
  std::size_t first_row = 0, end_row = 0;
  int digits = 6;  // significant digits of each value
};

// Written atomically: a failure leaves an existing file as it was.
void write_csv(const std::filesystem::path& path, const CsvTable<float>& table);
void write_csv(const std::filesystem::path& path, const CsvTable<double>& table);

}  // namespace dancevo::cli
