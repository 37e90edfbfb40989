#include "suffusion/fem/mixed_system_solver.hpp"

namespace suffusion::fem {

void MixedSystemSolver::set_equation_signs(const Eigen::VectorXd& signs) {
  sign_ = signs;
  displacement_equations_ = (signs.array() > 0.0).count();
  ldlt_analysed_ = lu_analysed_ = false;
}

bool MixedSystemSolver::factorize_ldlt(const Matrix& jacobian) {
  signed_ = sign_.asDiagonal() * jacobian;
  if (!ldlt_analysed_) {
    ldlt_.analyzePattern(signed_);
    ldlt_analysed_ = true;
  }
  ldlt_.factorize(signed_);
  if (ldlt_.info() != Eigen::Success) return false;
  const Eigen::VectorXd& d = ldlt_.vectorD();
  return d.allFinite() && (d.array() > 0.0).count() == displacement_equations_ &&
         (d.array() < 0.0).count() == d.size() - displacement_equations_;
}

bool MixedSystemSolver::factorize_lu(const Matrix& jacobian) {
  if (!lu_analysed_) {
    lu_.analyzePattern(jacobian);
    lu_analysed_ = true;
  }
  lu_.factorize(jacobian);
  return lu_.info() == Eigen::Success;
}

bool MixedSystemSolver::factorize(const Matrix& jacobian, bool pressure_block_definite) {
  symmetric_ = pressure_block_definite && factorize_ldlt(jacobian);
  return symmetric_ || factorize_lu(jacobian);
}

Eigen::VectorXd MixedSystemSolver::solve(const Eigen::VectorXd& rhs) {
  if (symmetric_) return ldlt_.solve(Eigen::VectorXd(sign_.asDiagonal() * rhs));
  return lu_.solve(rhs);
}

}  // namespace suffusion::fem
