// Head histories: the head drop h [m] at a dam's seepage point against time, from a scene's lists
// or a CSV (columns time_d, head_m), checked reading by reading. The dam scene reads its [head]
// with them, fem_ref's dam scene its [seepage] history.
#pragma once

#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/common/piecewise_linear.hpp"

namespace suffusion {

// (times [s], heads [m]) as a history, linear between readings, once each reading is checked:
// times >= 0 and increasing, 0 <= h <= 1000 m (the C ABI's readings). `where[k]` names reading k
// in the message, "heads.csv:7" or "key 'head.times[3]'". Throws BadInput.
PiecewiseLinear checked_head_history(std::vector<double> times_s, std::vector<double> heads_m,
                                     const std::vector<std::string>& where);

// The history in a CSV file: a header row naming time_d and head_m, then a row per reading
// (common/table_csv.hpp); each bad row named by file and line. Throws BadInput.
PiecewiseLinear read_head_history_csv(const std::string& path);

// The history a table's keys give: the CSV that `file_key` names (beside the scene file) when it
// is set, else the lists `times_key` (read in s) and `heads_key` [m], one head per time. Throws
// BadInput naming the key, or the file, line and value.
PiecewiseLinear table_head_history(const config::SceneTable& table, const std::string& file_key,
                                   const std::string& times_key, const std::string& heads_key);

}  // namespace suffusion
