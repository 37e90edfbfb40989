// Fitting the dam model (suffusion/predictor/dam_model.hpp) to fem_ref dam runs: which cells of
// the sweep's candidates (the watched points c00, c01, ...) it keeps, and the factors of each
// part, linear least squares wherever the model is linear in them:
//   gradient per head a_i      fem_ref's gradient at the cell over the head, runs without erosion;
//   cell stresses p', q        their means there;
//   discharge shape factor S   Q = S k_0 h, runs without erosion;
//   resistance shares rho_i    R - 1 = sum_i rho_i (k_0/k_i - 1) with R = S k_0 h / Q and k_i of
//                              fem_ref's f_c at the cell, eroding runs (non-negative least squares);
//   erosion scale              one factor on lambda_e, the misfit of the cells' f_c (a search in
//                              log scale: the model is not linear in it), then with the shares
//                              against the same misfit (BOBYQA from the least-squares start);
//   settlement per head c_j    and its lag tau_h, runs without erosion (the lag by a grid);
//   influence weights w        of the erosion's share (the run minus its twin) on the cells'
//                              lagged strains, ridge least squares, the lag tau_e by a grid;
//   areas                      the eroded fraction from the cells' fines losses (non-negative);
//   fines cell of a point      the kept cell whose f_c follows the point's best.
// Cells are kept by forward selection: each next the candidate that lowers the misfit of the
// erosion's share of the settlement most.
#pragma once

#include <string>
#include <vector>

#include "suffusion/predictor/dam_model.hpp"
#include "suffusion/training/dam_runs.hpp"

namespace suffusion::training {

inline const std::vector<std::string> dam_monitored_points{"crest", "slope_crest", "slope_toe", "seepage_point"};

struct DamFit {
  DamModelParams model;                  // the factors, with the soil of the first training run
  DamSettings settings;                  // the calibrated head range: the training's
  std::vector<std::string> cell_names;   // the candidates kept, in the model's order
  std::vector<std::string> point_names;  // dam_monitored_points
};

// The soil of a fem_ref dam scene as the model has it.
DamSoilParams dam_soil(const FemScene& scene);
// The fines of the whole section per metre of dam [m^2].
double dam_section_fines_m2(const FemScene& scene);

// cells: how many to keep (1..dam_max_cells, at most the candidates).
DamFit fit_dam(const std::vector<DamRunPair>& training, int cells);

struct DamPrediction {
  std::vector<DamOutput> outputs;  // at the run's t_s
  double wall_s = 0.0;             // of stepping them
};
// The fitted model with `run`'s soil, stepped at its days under its head history.
DamPrediction predict_dam_run(const DamFit& fit, const DamRun& run);

}  // namespace suffusion::training
