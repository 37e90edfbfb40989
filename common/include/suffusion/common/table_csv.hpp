// Reading a small numeric table from a CSV file: a header row naming the columns, then one row
// of numbers per line (a head history, a series of readings). Blank lines and lines starting with
// '#' are skipped. Every fault is a BadInput naming the file, the line and, where there is one,
// the column and the value, with what is accepted.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace suffusion {

struct CsvTable {
  std::vector<std::string> columns;         // the header's names, trimmed
  std::vector<std::vector<double>> values;  // per column, one value per data row
  std::vector<std::size_t> lines;           // per data row, its line in the file (1-based)
};

inline constexpr std::size_t max_csv_rows = 1000000;    // the bound on a table read into memory
inline constexpr std::size_t max_csv_bytes = 64u << 20;  // 64 MiB

// Reads `path`, whose header must hold every name of `required` (other columns are kept too).
// Values must be finite numbers. Throws BadInput.
CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& required);

// The values of column `name` (which must be there).
const std::vector<double>& csv_column(const CsvTable& table, const std::string& name);

}  // namespace suffusion
