// Right-preconditioned restarted GMRES (gmres.hpp) on random sparse unsymmetric systems, against
// a direct solve: without a preconditioner, with the exact one (one iteration), with the
// factorisation of a perturbed matrix (the Newton use: a factorisation of an earlier
// Jacobian), with restarts, at its iteration cap, and on bad input.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <random>
#include <stdexcept>
#include <vector>

#include "random_sparse.hpp"
#include "suffusion/fem/gmres.hpp"

namespace suffusion::fem {
namespace {

using Matrix = Eigen::SparseMatrix<double>;

// Local random matrices with the diagonal `diagonal` (dominant when it exceeds per_row).
Matrix random_matrix(int n, int per_row, double diagonal, unsigned seed) {
  return test::random_local_matrix(n, per_row, 20, false, seed, [diagonal](std::mt19937&) { return diagonal; });
}

LinearOperator product(const Matrix& A) {
  return [&A](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = A * in; };
}

struct Factorised {
  Eigen::SparseLU<Matrix> lu;
  explicit Factorised(const Matrix& A) { lu.compute(A); }
  LinearOperator inverse() {
    return [this](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = lu.solve(in); };
  }
};

const LinearOperator identity = [](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = in; };

double relative_residual(const Matrix& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (b - A * x).norm() / b.norm();
}

TEST(FemGmres, UnpreconditionedSolvesADominantSystem) {
  const Matrix A = random_matrix(300, 6, 8.0, 1);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(300);
  Eigen::VectorXd x;
  const GmresReport r = gmres(product(A), identity, b, x, {50, 200, 1e-10});
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.relative_residual, 1e-10);
  EXPECT_NEAR(r.relative_residual, relative_residual(A, x, b), 1e-14);  // the returned x's own
  const Eigen::VectorXd exact = Factorised(A).lu.solve(b);
  EXPECT_LT((x - exact).norm(), 1e-8 * exact.norm());
}

TEST(FemGmres, ExactPreconditionerConvergesInOneIteration) {
  const Matrix A = random_matrix(300, 6, 2.0, 2);  // not dominant: unpreconditioned GMRES is slow
  const Eigen::VectorXd b = Eigen::VectorXd::Random(300);
  Factorised exact(A);
  Eigen::VectorXd x;
  const GmresReport r = gmres(product(A), exact.inverse(), b, x, {30, 30, 1e-10});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE(relative_residual(A, x, b), 1e-10);
}

TEST(FemGmres, FactorisationOfAPerturbedMatrixPreconditionsInAFewIterations) {
  const Matrix A = random_matrix(2000, 6, 2.0, 3);
  Matrix earlier = A;  // every entry moved by up to 5 %, as the Jacobian of an earlier iterate
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> change(-0.05, 0.05);
  for (int k = 0; k < earlier.outerSize(); ++k) {
    for (Matrix::InnerIterator it(earlier, k); it; ++it) it.valueRef() *= 1.0 + change(rng);
  }
  const Eigen::VectorXd b = Eigen::VectorXd::Random(2000);
  Factorised stale(earlier);
  Eigen::VectorXd x, unpreconditioned;
  const GmresReport r = gmres(product(A), stale.inverse(), b, x, {30, 30, 1e-10});
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 12);
  EXPECT_LE(relative_residual(A, x, b), 1e-10);
  const GmresReport plain = gmres(product(A), identity, b, unpreconditioned, {30, 30, 1e-10});
  EXPECT_FALSE(plain.converged);  // what the preconditioner buys
}

TEST(FemGmres, RestartsReachTheToleranceWithMoreIterations) {
  const Matrix A = random_matrix(300, 6, 4.0, 5);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(300);
  Eigen::VectorXd full, restarted;
  const GmresReport f = gmres(product(A), identity, b, full, {100, 300, 1e-10});
  const GmresReport r = gmres(product(A), identity, b, restarted, {4, 300, 1e-10});
  EXPECT_TRUE(f.converged);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.iterations, f.iterations);
  EXPECT_LE(relative_residual(A, restarted, b), 1e-10);
}

TEST(FemGmres, StopsAtItsIterationCapAndReportsTheTrueResidual) {
  const Matrix A = random_matrix(300, 6, 2.0, 6);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(300);
  Eigen::VectorXd x;
  const GmresReport r = gmres(product(A), identity, b, x, {30, 3, 1e-10});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_NEAR(r.relative_residual, relative_residual(A, x, b), 1e-14);
  EXPECT_GT(r.relative_residual, 1e-10);
  EXPECT_LT(r.relative_residual, 1.0);  // the three iterations still reduced it
}

TEST(FemGmres, ZeroRightHandSideAndExactGuessNeedNoIteration) {
  const Matrix A = random_matrix(50, 4, 8.0, 7);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(50);
  GmresReport r = gmres(product(A), identity, Eigen::VectorXd::Zero(50), x);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(x.norm(), 0.0);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(50);
  Eigen::VectorXd exact = Factorised(A).lu.solve(b);
  r = gmres(product(A), identity, b, exact, {30, 30, 1e-10});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
}

TEST(FemGmres, LuckyBreakdownEndsWithTheSolution) {
  // A multiple of the identity: the first Krylov vector spans the solution.
  Matrix A(40, 40);
  A.setIdentity();
  A *= 3.0;
  const Eigen::VectorXd b = Eigen::VectorXd::Random(40);
  Eigen::VectorXd x;
  const GmresReport r = gmres(product(A), identity, b, x, {30, 30, 1e-14});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((x - b / 3.0).norm(), 1e-15 * b.norm());
}

TEST(FemGmres, RefusesBadSettingsAndAGuessOfTheWrongSize) {
  const Matrix A = random_matrix(20, 4, 8.0, 8);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(20);
  Eigen::VectorXd x;
  EXPECT_THROW(gmres(product(A), identity, b, x, {0, 10, 1e-8}), std::invalid_argument);
  EXPECT_THROW(gmres(product(A), identity, b, x, {10, -1, 1e-8}), std::invalid_argument);
  EXPECT_THROW(gmres(product(A), identity, b, x, {10, 10, 0.0}), std::invalid_argument);
  Eigen::VectorXd wrong = Eigen::VectorXd::Zero(7);
  EXPECT_THROW(gmres(product(A), identity, b, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace suffusion::fem
