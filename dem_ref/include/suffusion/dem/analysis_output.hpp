// The microstructure analysis of a DEM state for the run file (analysis.hpp): the
// columns of a test row and the named values of /summary.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "suffusion/common/run_file.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

// Z by contact type (c-c, c-f, f-f), alpha_c, alpha_n, beta_n, the mean c-f and f-f normal
// forces, e_c, e_f and the void ratios of 4 layers along z: the last columns of the run's
// series, in this order.
inline constexpr std::size_t microstructure_columns = 14;
std::vector<double> microstructure(const DemSystem& system);

// The analysis of a state in /summary, each name prefixed (e.g. "prepared_").
void write_analysis(RunWriter& writer, const std::string& prefix, const DemSystem& system);

}  // namespace suffusion::dem
