// A sparse LU solve of a general (unsymmetric) Newton system whose rows and columns have
// wildly different magnitudes, as the five-field erosion system has (forces in N/m next to
// volumes per step and fluxes): the matrix is first equilibrated by Ruiz' iteration (Ruiz
// 2001: rows and columns divided by the square roots of their largest entries until every
// row and column has a largest entry near 1), then factorised by SparseLU with the COLAMD
// ordering. The pattern is analysed again whenever it changes (entries that are exactly zero
// are not assembled, and some become nonzero only once the fines move: a factorisation on a
// stale analysis is inaccurate and stalls Newton). Solves take one step of iterative refinement.
#pragma once

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

namespace suffusion::fem {

class EquilibratedLU {
 public:
  using Matrix = Eigen::SparseMatrix<double>;
  bool factorize(const Matrix& matrix);  // false: singular
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs);

 private:
  Eigen::VectorXd row_scale_, column_scale_;
  Matrix scaled_;
  Eigen::SparseLU<Matrix> lu_;
  std::vector<Matrix::StorageIndex> outer_, inner_;  // the analysed pattern
};

}  // namespace suffusion::fem
