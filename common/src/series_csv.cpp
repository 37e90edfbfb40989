#include "suffusion/common/series_csv.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace suffusion {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string exact(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

void write_series_csv(const RunReader& run, std::ostream& out, Progress* progress) {
  std::vector<SeriesData> columns;
  for (const std::string& name : run.series_names()) columns.push_back(run.series(name));
  const std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
  for (const SeriesData& column : columns) {
    if (column.values.size() != rows) {
      throw std::runtime_error("run file " + run.path().string() + ": series '" + column.name +
                               "' has " + std::to_string(column.values.size()) +
                               " rows, series 't' has " + std::to_string(rows));
    }
    out << (&column == &columns.front() ? "" : ",") << csv_field(column.name + " [" + column.units + "]");
  }
  out << '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      out << (c ? "," : "") << exact(columns[c].values[r]);
    }
    out << '\n';
    if (progress) progress->update(static_cast<double>(r + 1));
  }
  if (progress) progress->finish();
}

void write_summary_csv(const RunReader& run, std::ostream& out) {
  out << "name,value,units,description\n";
  for (const SummaryValue& entry : run.summary()) {
    out << csv_field(entry.name) << ',' << exact(entry.value) << ',' << csv_field(entry.units)
        << ',' << csv_field(entry.description) << '\n';
  }
}

}  // namespace suffusion
