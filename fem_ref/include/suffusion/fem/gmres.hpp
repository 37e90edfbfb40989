// Restarted GMRES with right preconditioning (Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed. 2003, Alg 9.5): x = x_0 + M^-1 V y minimises the system's own residual
// ||b - A x||_2 over the Krylov space of A M^-1, so the tolerance bounds the true residual and
// not a preconditioned one. Modified Gram-Schmidt, Givens rotations for the small least-squares
// problem.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace suffusion::fem {

// Applies an operator: out = A in (out is assigned, whatever its size on entry).
using LinearOperator = std::function<void(const Eigen::VectorXd& in, Eigen::VectorXd& out)>;

struct GmresSettings {
  int restart = 30;                   // Krylov vectors kept between restarts
  int max_iterations = 30;            // applications of A M^-1 in all
  double relative_tolerance = 1e-8;   // stop at ||b - A x|| <= this ||b||
};

struct GmresReport {
  int iterations = 0;
  double relative_residual = 0.0;  // ||b - A x|| / ||b|| of the returned x (recomputed)
  bool converged = false;
};

// Solves A x = b from the initial guess in x (zero when x is empty). Throws
// std::invalid_argument for settings out of range (restart >= 1, max_iterations >= 0,
// tolerance > 0) or an x of the wrong size.
GmresReport gmres(const LinearOperator& apply_A, const LinearOperator& apply_M_inverse, const Eigen::VectorXd& b,
                  Eigen::VectorXd& x, const GmresSettings& settings = {});

}  // namespace suffusion::fem
