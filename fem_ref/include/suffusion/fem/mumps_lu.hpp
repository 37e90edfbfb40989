// A sparse direct solve by MUMPS (Amestoy et al. 2001), the sequential build: a multifrontal
// factorisation whose dense frontal matrices go through BLAS 3, on the PORD ordering (a
// nested dissection with minimum-degree leaves). On the five-field erosion systems it is 7 times
// faster than Eigen's SparseLU on COLAMD at 4e4 unknowns, and the gap grows with the unknowns
// (fem_erosion_bench). The factorisation is deterministic: a run and its resumed copy agree to
// the bit.
//
// The unsymmetric mode (LU with threshold pivoting) solves the five-field erosion system; the
// symmetric mode (LDL^T with 2x2 pivots, only the lower triangle is passed) solves the
// symmetrised Biot system, definite or not. The symbolic analysis is kept while the pattern
// stays the same; the rows and columns are scaled and the solution refined once.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace suffusion::fem {

class MumpsLU {
 public:
  using Matrix = Eigen::SparseMatrix<double>;
  enum class Symmetry { unsymmetric, symmetric_indefinite };

  explicit MumpsLU(Symmetry symmetry = Symmetry::unsymmetric);
  ~MumpsLU();
  MumpsLU(MumpsLU&&) noexcept;
  MumpsLU& operator=(MumpsLU&&) noexcept;

  // false: numerically singular. Any other failure of MUMPS (out of memory, bad input) throws
  // std::runtime_error with MUMPS' error code.
  bool factorize(const Matrix& matrix);
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs);
  // The substitutions only, without the refinement step (half the work): for a preconditioner,
  // whose Krylov method corrects the solution anyway.
  Eigen::VectorXd solve_unrefined(const Eigen::VectorXd& rhs);
  // Inertia of the last symmetric factorisation: the number of negative pivots.
  long negative_pivots() const;

 private:
  struct Instance;
  std::unique_ptr<Instance> instance_;
};

}  // namespace suffusion::fem
