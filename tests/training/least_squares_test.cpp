// The bounded least squares of the calibrations (training/least_squares.hpp) on a problem with
// two valleys: r = ((x - 2)(x + 1) / 2, 0.3 (x - 2)) over [-30, 4] has its global minimum at x = 2
// (sum of squares 0) and a local one where (x + 1)(2x - 1) = -0.36, at x = (-1 - sqrt 6.12) / 4
// = -0.8685 (sum of squares 0.78).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "suffusion/training/least_squares.hpp"

namespace suffusion::training {
namespace {

LeastSquaresProblem two_valleys() {
  LeastSquaresProblem p;
  p.lower = {-30.0};
  p.upper = {4.0};
  p.residual_count = 2;
  p.evaluate = [](const std::vector<double>& x, std::vector<double>& r, std::vector<double>* jacobian) {
    r[0] = 0.5 * (x[0] - 2.0) * (x[0] + 1.0);
    r[1] = 0.3 * (x[0] - 2.0);
    if (jacobian != nullptr) *jacobian = {0.5 * (2.0 * x[0] - 1.0), 0.3};
  };
  return p;
}

TEST(LeastSquares, TheLocalMethodAloneStaysInTheValleyOfItsStart) {
  LeastSquaresSettings local;
  local.global_evaluations = 0;
  const LeastSquaresResult r = solve_least_squares(two_valleys(), {-1.5}, local);
  EXPECT_NEAR(r.x[0], (-1.0 - std::sqrt(6.12)) / 4.0, 1e-6);
  EXPECT_GT(r.sum_of_squares, 0.7);
}

// Several global searches keep the best of them: the result is the lowest of the single searches
// from the same seeds, run one by one (neither the first nor the last of them), and it lies in
// the global valley.
TEST(LeastSquares, SeveralGlobalSearchesKeepTheLowestSumOfSquares) {
  LeastSquaresSettings settings;
  settings.global_evaluations = 10;  // a short search, so that single searches differ
  settings.seed = 4;  // seeds 4, 6 and 7 end in the local valley, 5 in the global one
  settings.global_starts = 4;
  const LeastSquaresResult best = solve_least_squares(two_valleys(), {-1.5}, settings);
  double lowest = 1e300, highest = 0.0;
  for (int k = 0; k < settings.global_starts; ++k) {
    LeastSquaresSettings single = settings;
    single.global_starts = 1;
    single.seed = settings.seed + static_cast<unsigned>(k);
    const double sum_of_squares = solve_least_squares(two_valleys(), {-1.5}, single).sum_of_squares;
    lowest = std::min(lowest, sum_of_squares);
    highest = std::max(highest, sum_of_squares);
  }
  ASSERT_GT(highest, 0.7) << "some single search ends in the local valley";
  EXPECT_EQ(best.sum_of_squares, lowest);
  EXPECT_NEAR(best.x[0], 2.0, 1e-6);
  EXPECT_LT(best.sum_of_squares, 1e-12);
}

TEST(LeastSquares, RefusesFewerThanOneGlobalSearch) {
  LeastSquaresSettings settings;
  settings.global_starts = 0;
  EXPECT_THROW(solve_least_squares(two_valleys(), {0.0}, settings), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::training
