// The `report trends` step: the trends the CFD-DEM reference must reproduce (thesis §6.2.2 and
// §3.3.3), on the scaled scenes, N seeds each (all of them, or those named by --trend, with only
// the scenes they need):
// 1. mass loss rises with the hydraulic gradient (`gradient`; Table 6.2 cases 1, 3, 5: i = 2, 4, 12
//    at p = 50 kPa, eta = 0) and levels off (`levels-off`: its rise per unit gradient from 4 to 12
//    below that from 2 to 4); one seed prepares the same sample for the three, so these are paired;
// 2. mass loss falls as the mean stress rises (`mean-stress`; cases 3, 7: p = 50, 150 kPa);
// 3. anisotropic stress erodes more (`eta`: cases 3, 11, eta = 0, 0.75; `t2`, `t4`: Table 3.1 T1
//    against T2, T4, eta = 0, 0.43, -0.27; `t2-r6`, `t4-r6`: the same at the thesis' size ratio 6);
// 4. the critical gradient rises with the confining stress (`critical-gradient`; Table 3.1 T1, T11:
//    50, 150 kPa).
// Trends 1-3 are paired: the Table 6.2 cases are all consolidated to 50 kPa and T1, T2, T4 (both sizes) to
// sigma_r = 50 kPa before their loading stage, so one seed gives them one sample. T11 is
// consolidated to its own 150 kPa (thesis §3.2.1), so trend 4 compares samples.
// With --starts K each seed's sample is run from K starts: its gravity balance ended at K settling
// windows, (1 + 0.2 (k - (K - 1) / 2)) times the scene's (0.8, 1, 1.2 times for K = 3), so that the
// verdicts also weigh how far one run moves when its start moves a little, not the seed scatter alone.
// A trend holds when the difference, in the thesis' direction, exceeds its standard error (of the
// per-run differences on one sample when paired, else the two means' errors combined; over seeds
// and starts by training/replicate_mean.hpp); it is contradicted when it exceeds it the other way,
// and unresolved otherwise. With --check the command exits 1 unless every trend it reports holds
// (the long checks use it). Writes OUT_DIR/trends[-fidelityF].md and .csv, named also by the keys
// given with --trend and by the starts when K > 1. With --resume the runs this build made before are
// kept (rve_runs.hpp).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "suffusion/training/rve_runs.hpp"

namespace suffusion::training {

struct TrendsOptions {
  EnsembleOptions ensemble;
  int starts = 1;                 // runs of each seed's sample, the gravity balance ended at as many settling windows
  std::vector<std::string> keys;  // the trends to report; empty: all
  bool check = false;             // fail unless every reported trend holds
};

// The keys of every trend, in the report's order.
std::vector<std::string> trend_keys();

// Runs the scenes of the trends chosen (progress on `progress`), writes the table and CSV, prints
// each trend's difference and verdict and the files written on `out` (and with options.check
// whether the check passed); false when options.check and a reported trend does not hold. Throws
// BadInput for a missing scene or starts around a scene without a settling window,
// std::runtime_error when a run fails.
bool report_trends(const TrendsOptions& options, std::ostream& out, std::ostream& progress);

}  // namespace suffusion::training
