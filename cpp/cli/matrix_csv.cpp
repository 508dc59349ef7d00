#include "cli/matrix_csv.hpp"

#include <cstdio>

#include "common/atomic_file.hpp"

namespace dancevo::cli {

void write_csv(const std::filesystem::path& path, const CsvTable& table) {
  std::string text = "time";
  for (const auto& name : table.names) text += "," + name;
  text += "\n";
  const std::size_t columns = table.names.size();
  char cell[48];
  for (std::size_t row = table.first_row; row < table.end_row; ++row) {
    std::snprintf(cell, sizeof(cell), "%.6f", static_cast<double>(row) * table.row_seconds);
    text += cell;
    for (std::size_t c = 0; c < columns; ++c) {
      std::snprintf(cell, sizeof(cell), ",%.*g", table.digits, table.values[row * columns + c]);
      text += cell;
    }
    text += "\n";
  }
  write_file_atomically(path, text);
}

}  // namespace dancevo::cli
