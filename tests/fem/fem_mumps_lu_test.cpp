// MumpsLU against Eigen's SparseLU on random sparse systems: both orderings (AMF below 1000
// equations, PORD above), both modes, a change of pattern between factorisations, a singular
// matrix and a matrix that is not square.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/SparseLU>

#include "random_sparse.hpp"
#include "suffusion/fem/mumps_lu.hpp"

namespace suffusion::fem {
namespace {

using Matrix = Eigen::SparseMatrix<double>;

// Local random matrices whose diagonal does not dominate (so that pivoting matters).
Matrix random_matrix(int n, int per_row, bool symmetric, unsigned seed) {
  return test::random_local_matrix(n, per_row, 30, symmetric, seed, [per_row](std::mt19937& rng) {
    return 0.5 * per_row * std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  });
}

Eigen::VectorXd reference_solution(const Matrix& A, const Eigen::VectorXd& b) {
  Eigen::SparseLU<Matrix> lu(A);
  return lu.solve(b);
}

void expect_solves(MumpsLU& solver, const Matrix& A, unsigned seed) {
  const Eigen::VectorXd b = Eigen::VectorXd::Random(A.rows());
  ASSERT_TRUE(solver.factorize(A));
  const Eigen::VectorXd x = solver.solve(b);
  const Eigen::VectorXd expected = reference_solution(A, b);
  EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm()) << "n = " << A.rows() << ", seed " << seed;
  EXPECT_LT((A * x - b).norm(), 1e-12 * A.norm() * x.norm());  // backward stable
}

TEST(FemMumpsLU, SolvesUnsymmetricSystemsAsSparseLU) {
  for (const int n : {40, 3000}) {
    MumpsLU solver;
    expect_solves(solver, random_matrix(n, 6, false, 1), 1);
  }
}

TEST(FemMumpsLU, SolvesSymmetricIndefiniteSystemsFromTheLowerTriangle) {
  for (const int n : {40, 3000}) {
    MumpsLU solver(MumpsLU::Symmetry::symmetric_indefinite);
    const Matrix A = random_matrix(n, 4, true, 2);
    expect_solves(solver, A, 2);
    EXPECT_GT(solver.negative_pivots(), 0);  // random diagonal signs: indefinite
    EXPECT_LT(solver.negative_pivots(), n);
  }
}

// The same solver on new values (the analysis kept) and on a new pattern (analysed again).
TEST(FemMumpsLU, RefactorisesNewValuesAndNewPatterns) {
  MumpsLU solver;
  Matrix A = random_matrix(2000, 5, false, 3);
  expect_solves(solver, A, 3);
  A *= 3.0;
  A.coeffRef(0, 0) += 1.0;
  expect_solves(solver, A, 3);
  expect_solves(solver, random_matrix(2000, 5, false, 4), 4);
  expect_solves(solver, random_matrix(500, 5, false, 5), 5);
}

TEST(FemMumpsLU, ReportsSingularAndRejectsRectangularMatrices) {
  Matrix singular = random_matrix(50, 4, false, 6);
  singular.prune([](Eigen::Index row, Eigen::Index, double) { return row != 7; });  // an empty row
  singular.coeffRef(7, 3) = 0.0;  // kept in the pattern, zero in value
  MumpsLU solver;
  EXPECT_FALSE(solver.factorize(singular));
  EXPECT_THROW(solver.factorize(Matrix(4, 5)), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::fem
