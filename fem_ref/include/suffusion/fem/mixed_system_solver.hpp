// The sparse direct solve of the mixed element's Newton systems. With its pressure rows
// negated the Jacobian of Biot's equations is symmetric, and quasi-definite whenever the
// pressure block is definite (a drained step of a body with a drained boundary, or storage):
// such a matrix has an LDL^T factorisation for any symmetric ordering without pivoting
// (Vanderbei 1995), 2-3 times faster here than a pivoting LU. The factorisation is checked by
// its inertia (as many positive pivots as displacement equations); a system that fails it, or
// one with a zero pressure block (the undrained step), is solved by SparseLU.
#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace suffusion::fem {

class MixedSystemSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  // +1 for a displacement equation, -1 for a pressure equation; a new numbering resets the
  // analysed patterns.
  void set_equation_signs(const Eigen::VectorXd& signs);
  // false: the matrix is singular for both factorisations.
  bool factorize(const Matrix& jacobian, bool pressure_block_definite);
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs);
  bool symmetric() const { return symmetric_; }  // the last factorisation was LDL^T

 private:
  bool factorize_ldlt(const Matrix& jacobian);
  bool factorize_lu(const Matrix& jacobian);

  Eigen::VectorXd sign_;
  long displacement_equations_ = 0;
  Matrix signed_;
  Eigen::SimplicialLDLT<Matrix> ldlt_;
  Eigen::SparseLU<Matrix> lu_;  // COLAMD ordering (AMD made it 29 times slower)
  bool ldlt_analysed_ = false, lu_analysed_ = false, symmetric_ = false;
};

}  // namespace suffusion::fem
