// Head histories: the head drop h [m] at a dam's seepage point against time, from a scene's lists
// or a CSV (columns time_d, head_m), checked reading by reading. The dam scene reads its [head]
// with them; fem_ref's seepage history makes the same checks (fem_scene.cpp) and could call them.
#pragma once

#include <string>
#include <vector>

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

}  // namespace suffusion
