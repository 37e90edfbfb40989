// The bound on what a run writes, checked with the scene before the run starts: a scene whose
// output settings would write more than max_series_rows rows is refused, naming the key to
// change.
#pragma once

#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/common/run_file.hpp"

namespace suffusion::config {

// Appends a diagnostic on `key` when `rows`, the rows the scene's settings would write, exceed
// max_series_rows; `how` says how the rows follow from the keys.
inline void check_series_rows(const SceneTable& table, const std::string& key, double rows, const std::string& how,
                              std::vector<Diagnostic>& out) {
  if (rows <= static_cast<double>(max_series_rows)) return;
  const KeySpec& spec = *table.schema().find(key);
  const double value = spec.kind == ValueKind::integer ? static_cast<double>(table.integer(key)) : table.real(key) / spec.to_si;
  out.push_back(table.diagnose(key, "key '" + key + "' = " + format_number(value) + (spec.unit == "-" ? "" : " " + spec.unit) +
                                        ": the run would write " + format_number(rows) + " rows (" + how + "); at most " +
                                        std::to_string(max_series_rows) + " are accepted"));
}

}  // namespace suffusion::config
