// Bounded nonlinear least squares for the calibrations: minimise 1/2 sum_j r_j(x)^2 over the box
// [lower, upper], first by a seeded global search (NLopt's controlled random search with local
// mutation, GN_CRS2_LM: the fits of Eqs 6.1-6.2 have several valleys), then by a local
// gradient method from its best point (NLopt's SLSQP with the analytic gradient J^T r). The
// global search may run from several seeds, each polished locally, keeping the lowest sum of
// squares: one search of the erosion law's box can settle in a poor valley, and which one
// depends on its seed.
// Standard errors from the Jacobian at the optimum: cov = s^2 (J^T J)^-1 with
// s^2 = sum r^2 / (m - n) (GSL gsl_multifit_covar).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace suffusion::training {

struct LeastSquaresProblem {
  std::vector<double> lower, upper;  // bounds of the variables
  std::size_t residual_count = 0;
  // Fills the residuals and, when `jacobian` is given, dr_j/dx_i row-major (j * n + i).
  std::function<void(const std::vector<double>& x, std::vector<double>& residuals, std::vector<double>* jacobian)>
      evaluate;
};

struct LeastSquaresSettings {
  unsigned seed = 1;              // of the global search: the fit is reproducible
  int global_evaluations = 4000;     // per start; 0: the local method only, from the start
  int global_starts = 1;             // global searches (seeds seed, seed + 1, ...), the best kept
  int local_evaluations = 4000;
  double relative_tolerance = 1e-12;  // of the objective, local stage
};

struct LeastSquaresResult {
  std::vector<double> x;
  std::vector<double> standard_error;  // NaN where J^T J is singular
  std::vector<bool> at_bound;          // within 1e-9 of the box (relative to its width)
  double sum_of_squares = 0.0;
  int evaluations = 0;
  bool converged = true;  // false: the local method stopped at its evaluation limit
};

// Throws std::invalid_argument for inconsistent bounds or a start outside them, fewer residuals
// than variables, or non-finite residuals at the start; std::runtime_error when NLopt fails.
LeastSquaresResult solve_least_squares(const LeastSquaresProblem& problem, const std::vector<double>& start,
                                       const LeastSquaresSettings& settings = {});

}  // namespace suffusion::training
