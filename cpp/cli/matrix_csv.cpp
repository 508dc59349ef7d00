#include "cli/matrix_csv.hpp"

#include <cstdio>

#include "common/atomic_file.hpp"

namespace dancevo::cli {

namespace {

template <typename Value>
void write_any(const std::filesystem::path& path, const CsvTable<Value>& table) {
  std::string text = "time";
  for (const auto& name : table.names) text += "," + name;
  text += "\n";
  const std::size_t columns = table.names.size();
  char cell[48];
  for (std::size_t row = table.first_row; row < table.end_row; ++row) {
    std::snprintf(cell, sizeof(cell), "%.6f", static_cast<double>(row) * table.row_seconds);
    text += cell;
    for (std::size_t c = 0; c < columns; ++c) {
      std::snprintf(cell, sizeof(cell), ",%.*g", table.digits,
                    static_cast<double>(table.values[row * columns + c]));
      text += cell;
    }
    text += "\n";
  }
  write_file_atomically(path, text);
}

}  // namespace

void write_csv(const std::filesystem::path& path, const CsvTable<float>& table) {
  write_any(path, table);
}
void write_csv(const std::filesystem::path& path, const CsvTable<double>& table) {
  write_any(path, table);
}

}  // namespace dancevo::cli
