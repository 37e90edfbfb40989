// The `train report` step: the validation report of a fitted erosion law (a parameter file
// written by `train fit`) on the runs it was fitted to and the runs it was not (told apart by
// the file's fitted_to):
//  - OUT_DIR/report.md: the parameters with standard errors and bootstrap intervals beside thesis
//    Table 6.3, and the rms error and R^2 of every run's mass-loss curve;
//  - OUT_DIR/curves-SCENE.png and OUT_DIR/curves.csv: each scene's reference curves and the law's;
//  - OUT_DIR/speed_accuracy.csv and .png: for the held-out scenes, the error of each model level
//    against its wall time per case, log-log. The reference of a scene is its lowest-seed run in
//    the catalogues; the levels are the predictor with the fitted law, the reference solver's
//    other seeds (its own scatter), and the runs of the `compare` catalogues (other fidelities).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "suffusion/common/config.hpp"

namespace suffusion::training {

struct TrainReportOptions {
  std::string params_file;          // as the report names it
  std::vector<std::string> inputs;  // the catalogues (.csv) or run files fitted to and held out
  std::vector<std::string> compare;  // catalogues of the same scenes at other fidelities
  std::string out_dir = "docs/figures/train";
};

// Writes the report from `params` (the validated table of options.params_file, kind =
// "element_params"); prints its path, the levels' table and the pooled errors to `report`, and a
// warning when no run was held out to `warnings`. Throws BadInput for runs it cannot read.
void write_train_report(const TrainReportOptions& options, const config::SceneTable& params, std::ostream& report,
                        std::ostream& warnings);

}  // namespace suffusion::training
