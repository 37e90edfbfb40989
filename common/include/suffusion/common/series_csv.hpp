// CSV export of a run file for spreadsheet users.
//
// Series: one header row "t [s],mass_loss_ratio [-],...", then one row per time, each value
// written with enough digits (%.17g) to read back to the same double.
// Summary: rows "name,value,units,description".
#pragma once

#include <iosfwd>

#include "suffusion/common/progress.hpp"
#include "suffusion/common/run_file.hpp"

namespace suffusion {

// Throws std::runtime_error if the series of the file differ in length.
void write_series_csv(const RunReader& run, std::ostream& out, Progress* progress = nullptr);

void write_summary_csv(const RunReader& run, std::ostream& out);

}  // namespace suffusion
