// The sparse direct solve of the mixed element's Newton systems. With its pressure rows
// negated the Jacobian of Biot's equations is symmetric, quasi-definite when the pressure block
// is definite (a drained step, or storage) and indefinite with a zero pressure block (the
// undrained step): MUMPS' symmetric LDL^T with 2x2 pivots (mumps_lu.hpp) factorises both, with
// half the entries and half the work of an LU.
#pragma once

#include <Eigen/SparseCore>

#include "suffusion/fem/mumps_lu.hpp"

namespace suffusion::fem {

class MixedSystemSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  // +1 for a displacement equation, -1 for a pressure equation.
  void set_equation_signs(const Eigen::VectorXd& signs) { sign_ = signs; }
  // false: the matrix is singular.
  bool factorize(const Matrix& jacobian);
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs);
  // Of the last factorisation: the negative pivots of the sign-flipped matrix (as many as
  // pressure equations when it is quasi-definite).
  long negative_pivots() const { return ldlt_.negative_pivots(); }

 private:
  Eigen::VectorXd sign_;
  Matrix signed_;
  MumpsLU ldlt_{MumpsLU::Symmetry::symmetric_indefinite};
};

}  // namespace suffusion::fem
