#include "suffusion/common/table_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"

namespace suffusion {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& required) {
  const std::string file = printable(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw BadInput(file + ": no such CSV file (accepted: a regular file with a header row and rows of numbers)");
  }
  if (std::filesystem::file_size(path, ec) > max_csv_bytes) {
    throw BadInput(file + ": larger than " + std::to_string(max_csv_bytes >> 20) + " MiB; accepted at most that");
  }
  std::ifstream in(path);
  if (!in) throw BadInput(file + ": cannot be opened");
  CsvTable table;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const std::vector<std::string> cells = split(content);
    const std::string where = file + ":" + std::to_string(line_number);
    if (table.columns.empty()) {
      table.columns = cells;
      for (const std::string& name : required) {
        if (std::find(cells.begin(), cells.end(), name) == cells.end()) {
          std::string names;
          for (const std::string& r : required) names += (names.empty() ? "" : ",") + r;
          throw BadInput(where + ": the header has no column '" + printable(name) + "'; accepted: a header naming " + names);
        }
      }
      table.values.resize(cells.size());
      continue;
    }
    if (cells.size() != table.columns.size()) {
      throw BadInput(where + ": " + std::to_string(cells.size()) + " values; the header names " +
                     std::to_string(table.columns.size()) + " columns");
    }
    if (table.lines.size() == max_csv_rows) {
      throw BadInput(where + ": more than " + std::to_string(max_csv_rows) + " rows; accepted at most that");
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const char* text = cells[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(text, &end);
      if (cells[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x)) {
        throw BadInput(where + ": column '" + printable(table.columns[c]) + "' = '" + printable(cells[c]) +
                       "': not a finite number");
      }
      table.values[c].push_back(x);
    }
    table.lines.push_back(line_number);
  }
  if (table.columns.empty()) throw BadInput(file + ": empty; accepted: a header row and rows of numbers");
  return table;
}

const std::vector<double>& csv_column(const CsvTable& table, const std::string& name) {
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) throw std::invalid_argument("csv_column: no column '" + name + "'");
  return table.values[static_cast<std::size_t>(it - table.columns.begin())];
}

}  // namespace suffusion
