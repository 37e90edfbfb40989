#include "suffusion/training/least_squares.hpp"

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlin.h>
#include <nlopt.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace suffusion::training {

namespace {

struct Objective {
  const LeastSquaresProblem* problem;
  std::vector<double> residuals, jacobian;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  auto& o = *static_cast<Objective*>(data);
  const std::vector<double> point(x, x + n);
  o.problem->evaluate(point, o.residuals, gradient != nullptr ? &o.jacobian : nullptr);
  ++o.evaluations;
  double sum = 0.0;
  for (const double r : o.residuals) sum += r * r;
  if (!std::isfinite(sum)) return std::numeric_limits<double>::max();  // steer the search away
  if (gradient != nullptr) {
    for (unsigned i = 0; i < n; ++i) {
      gradient[i] = 0.0;
      for (std::size_t j = 0; j < o.residuals.size(); ++j) gradient[i] += o.jacobian[j * n + i] * o.residuals[j];
    }
  }
  return 0.5 * sum;
}

// Returns NLopt's result; throws when it failed outright.
nlopt_result minimise(nlopt_algorithm algorithm, const LeastSquaresProblem& p, Objective& o, std::vector<double>& x,
                      int evaluations, double tolerance) {
  const auto n = static_cast<unsigned>(x.size());
  nlopt_opt opt = nlopt_create(algorithm, n);
  nlopt_set_lower_bounds(opt, p.lower.data());
  nlopt_set_upper_bounds(opt, p.upper.data());
  nlopt_set_min_objective(opt, objective, &o);
  nlopt_set_maxeval(opt, evaluations);
  if (tolerance > 0.0) nlopt_set_ftol_rel(opt, tolerance);
  double value = 0.0;
  const nlopt_result result = nlopt_optimize(opt, x.data(), &value);
  nlopt_destroy(opt);
  if (result < 0 && result != NLOPT_ROUNDOFF_LIMITED) {
    throw std::runtime_error(std::string("least squares: ") + nlopt_algorithm_name(algorithm) + " failed (NLopt code " +
                             std::to_string(static_cast<int>(result)) + ")");
  }
  return result;
}

}  // namespace

LeastSquaresResult solve_least_squares(const LeastSquaresProblem& p, const std::vector<double>& start,
                                       const LeastSquaresSettings& s) {
  const std::size_t n = start.size();
  if (p.lower.size() != n || p.upper.size() != n) throw std::invalid_argument("least squares: bounds of the wrong size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.lower[i] < p.upper[i]) || !(start[i] >= p.lower[i] && start[i] <= p.upper[i])) {
      throw std::invalid_argument("least squares: variable " + std::to_string(i) + " starts at " + std::to_string(start[i]) +
                                  ", outside its bounds [" + std::to_string(p.lower[i]) + ", " + std::to_string(p.upper[i]) +
                                  "]");
    }
  }
  if (p.residual_count <= n) {
    throw std::invalid_argument("least squares: " + std::to_string(p.residual_count) + " residuals for " +
                                std::to_string(n) + " variables; need more residuals than variables");
  }
  if (s.global_starts < 1) throw std::invalid_argument("least squares: global_starts must be at least 1");
  Objective o{&p, std::vector<double>(p.residual_count), std::vector<double>(p.residual_count * n)};
  const double at_start = objective(static_cast<unsigned>(n), start.data(), nullptr, &o);
  if (at_start == std::numeric_limits<double>::max()) {
    throw std::invalid_argument("least squares: the residuals are not finite at the start");
  }
  LeastSquaresResult result;
  result.x = start;
  result.sum_of_squares = 2.0 * at_start;
  const int starts = s.global_evaluations > 0 ? s.global_starts : 1;  // the local method alone is deterministic
  for (int k = 0; k < starts; ++k) {
    std::vector<double> x = start;
    if (s.global_evaluations > 0) {
      nlopt_srand(s.seed + static_cast<unsigned>(k));
      minimise(NLOPT_GN_CRS2_LM, p, o, x, s.global_evaluations, 0.0);
    }
    const nlopt_result local = minimise(NLOPT_LD_SLSQP, p, o, x, s.local_evaluations, s.relative_tolerance);
    const double sum_of_squares = 2.0 * objective(static_cast<unsigned>(n), x.data(), nullptr, &o);
    if (sum_of_squares < result.sum_of_squares) {
      result.sum_of_squares = sum_of_squares;
      result.x = x;
      result.converged = local != NLOPT_MAXEVAL_REACHED && local != NLOPT_MAXTIME_REACHED;
    }
  }
  const std::vector<double>& x = result.x;
  result.evaluations = o.evaluations;
  p.evaluate(x, o.residuals, &o.jacobian);
  const std::size_t m = p.residual_count;
  gsl_matrix* jacobian = gsl_matrix_alloc(m, n);
  gsl_matrix* covariance = gsl_matrix_alloc(n, n);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < n; ++i) gsl_matrix_set(jacobian, j, i, o.jacobian[j * n + i]);
  }
  gsl_multifit_covar(jacobian, 1e-12, covariance);
  const double variance = result.sum_of_squares / static_cast<double>(m - n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c = gsl_matrix_get(covariance, i, i);
    result.standard_error.push_back(c > 0.0 ? std::sqrt(variance * c) : std::numeric_limits<double>::quiet_NaN());
    const double width = p.upper[i] - p.lower[i];
    result.at_bound.push_back(x[i] - p.lower[i] <= 1e-9 * width || p.upper[i] - x[i] <= 1e-9 * width);
  }
  gsl_matrix_free(jacobian);
  gsl_matrix_free(covariance);
  return result;
}

}  // namespace suffusion::training
