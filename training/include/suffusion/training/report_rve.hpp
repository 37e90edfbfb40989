// The `report rve` step: the scaled suffusion scenes of thesis Table 3.1
// (configs/scenes/rve/t*.toml), each run with N seeds, in a Markdown table and a CSV beside the
// thesis' values (§3.3.1 final mass loss, §3.3.3 critical gradients): grains, prepared e, final
// mass loss, critical gradient, lambda_e (Eq 4.6) and wall time.
#pragma once

#include <iosfwd>

#include "suffusion/training/rve_runs.hpp"

namespace suffusion::training {

// Runs the scenes (progress on `progress`), writes OUT_DIR/rve-table3-1[-fidelityF].md and .csv
// and names them on `out`. Throws BadInput when there are no scenes (not run from the
// repository root), std::runtime_error when a run fails.
void report_rve(const EnsembleOptions& options, std::ostream& out, std::ostream& progress);

}  // namespace suffusion::training
