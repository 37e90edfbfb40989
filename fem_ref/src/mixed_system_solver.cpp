#include "suffusion/fem/mixed_system_solver.hpp"

namespace suffusion::fem {

bool MixedSystemSolver::factorize(const Matrix& jacobian) {
  signed_ = sign_.asDiagonal() * jacobian;
  return ldlt_.factorize(signed_);
}

Eigen::VectorXd MixedSystemSolver::solve(const Eigen::VectorXd& rhs) {
  return ldlt_.solve(Eigen::VectorXd(sign_.asDiagonal() * rhs));
}

}  // namespace suffusion::fem
