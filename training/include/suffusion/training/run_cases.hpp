// Erosion cases from suffusion run files (`suffusion dem` with test.type = "suffusion"): the
// rows of the test (phase 4), time from its start, the mass-loss ratio, and the conditions the
// law responds to as means over the test: v_f the superficial (Darcy) velocity, p' and
// eta = max(q / p', 0) from the walls' stresses. The law holds its conditions constant, so only runs at
// a constant gradient (the Table 6.2 scenes) are accepted.
#pragma once

#include <filesystem>
#include <vector>

#include "suffusion/training/erosion_fit.hpp"

namespace suffusion::training {

// Throws std::invalid_argument naming the file: not a dem_ref run file, no suffusion test, a
// gradient that changes, fewer than 3 rows.
ErosionCase erosion_case_from_run(const std::filesystem::path& run_file, double peak_stress_ratio);

}  // namespace suffusion::training
