// `suffusion train fit-dam`: the dam model fitted to a dam sweep at several cell counts and
// measured, in the same run, on the sweep's held-out runs against fem_ref (coarse mesh, and
// the fine mesh where a fine twin ran): the figures of docs/dam-model.md, charts beside them;
// and the written set stepped at readings 1 to 14 days apart (what longer steps cost).
//
// Held out: every run with a seasonal head history (a shape the fit never sees) and every fifth
// of the others (run04, run09, ...). A target figure is over the output days at which fem_ref's
// value is at least a tenth of its largest in the run (relative errors of a near-zero
// settlement say nothing).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace suffusion::training {

struct DamFitOptions {
  std::string sweep_file;               // kind = "sweep", its runs in out_dir
  std::string fine_sweep_file;          // optional: the fine-mesh twins (fine-NAME.h5)
  std::vector<int> cell_counts{1, 2, 4, 8, 16};
  int written_cells = 8;                // the fit written to `out`
  std::string out;                      // the dam parameter file (.toml)
  std::string report_dir;               // charts and figures
};

// Exit 0 when the fit is written.
int fit_and_report_dam(const DamFitOptions& options, std::ostream& out);

}  // namespace suffusion::training
