#include "suffusion/element_files/head_history.hpp"

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/common/table_csv.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

PiecewiseLinear checked_head_history(std::vector<double> times_s, std::vector<double> heads_m,
                                     const std::vector<std::string>& where) {
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    const double day = times_s[k] / units::day;
    if (k > 0 && times_s[k] <= times_s[k - 1]) {
      throw BadInput(where[k] + ": time " + format_number(day) + " d is not after the previous " +
                     format_number(times_s[k - 1] / units::day) + " d; accepted: increasing times");
    }
    if (!(times_s[k] >= 0.0)) throw BadInput(where[k] + ": time " + format_number(day) + " d; accepted: >= 0");
    if (!(heads_m[k] >= 0.0 && heads_m[k] <= 1e3)) {
      throw BadInput(where[k] + ": head " + format_number(heads_m[k]) +
                     " m; accepted: 0 to 1000 m (the head drop at the seepage point: water flows toward it)");
    }
  }
  return {std::move(times_s), std::move(heads_m)};
}

PiecewiseLinear read_head_history_csv(const std::string& path) {
  const CsvTable csv = read_csv_table(path, {"time_d", "head_m"});
  if (csv.lines.empty()) throw BadInput(printable(path) + ": no readings; accepted: at least one row");
  std::vector<double> times_s = csv_column(csv, "time_d");
  for (double& t : times_s) t *= units::day;
  std::vector<std::string> where;
  for (const std::size_t line : csv.lines) where.push_back(printable(path) + ":" + std::to_string(line));
  return checked_head_history(std::move(times_s), csv_column(csv, "head_m"), where);
}

PiecewiseLinear table_head_history(const config::SceneTable& table, const std::string& file_key,
                                   const std::string& times_key, const std::string& heads_key) {
  if (!table.text(file_key).empty()) return read_head_history_csv(table.beside_file(table.text(file_key)));
  const std::vector<double>& times = table.reals(times_key);
  const std::vector<double>& heads = table.reals(heads_key);
  if (times.size() != heads.size()) {
    throw BadInput("key '" + heads_key + "' holds " + std::to_string(heads.size()) + " heads for the " +
                   std::to_string(times.size()) + " days of " + times_key + "; accepted: one per day");
  }
  std::vector<std::string> where;
  for (std::size_t k = 0; k < times.size(); ++k) where.push_back("key '" + times_key + "[" + std::to_string(k) + "]'");
  return checked_head_history(times, heads, where);
}

}  // namespace suffusion
