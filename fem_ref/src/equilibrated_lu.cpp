#include "suffusion/fem/equilibrated_lu.hpp"

#include <algorithm>
#include <cmath>

namespace suffusion::fem {

bool EquilibratedLU::factorize(const Matrix& matrix) {
  constexpr int passes = 4;  // the largest entries are within a factor 2 of 1 after 2-3 passes
  scaled_ = matrix;
  row_scale_ = Eigen::VectorXd::Ones(matrix.rows());
  column_scale_ = Eigen::VectorXd::Ones(matrix.cols());
  for (int pass = 0; pass < passes; ++pass) {
    Eigen::VectorXd row_max = Eigen::VectorXd::Zero(scaled_.rows()), column_max = Eigen::VectorXd::Zero(scaled_.cols());
    for (int k = 0; k < scaled_.outerSize(); ++k) {
      for (Matrix::InnerIterator it(scaled_, k); it; ++it) {
        const double a = std::abs(it.value());
        row_max[it.row()] = std::max(row_max[it.row()], a);
        column_max[it.col()] = std::max(column_max[it.col()], a);
      }
    }
    for (Eigen::Index i = 0; i < row_max.size(); ++i) row_max[i] = row_max[i] > 0.0 ? 1.0 / std::sqrt(row_max[i]) : 1.0;
    for (Eigen::Index j = 0; j < column_max.size(); ++j) {
      column_max[j] = column_max[j] > 0.0 ? 1.0 / std::sqrt(column_max[j]) : 1.0;
    }
    scaled_ = row_max.asDiagonal() * scaled_ * column_max.asDiagonal();
    row_scale_ = row_scale_.cwiseProduct(row_max);
    column_scale_ = column_scale_.cwiseProduct(column_max);
  }
  scaled_.makeCompressed();
  const auto* outer = scaled_.outerIndexPtr();
  const auto* inner = scaled_.innerIndexPtr();
  const auto columns = static_cast<std::size_t>(scaled_.outerSize()) + 1;
  const auto entries = static_cast<std::size_t>(scaled_.nonZeros());
  if (outer_.size() != columns || inner_.size() != entries || !std::equal(outer_.begin(), outer_.end(), outer) ||
      !std::equal(inner_.begin(), inner_.end(), inner)) {
    lu_.analyzePattern(scaled_);
    outer_.assign(outer, outer + columns);
    inner_.assign(inner, inner + entries);
  }
  lu_.factorize(scaled_);
  return lu_.info() == Eigen::Success;
}

// A x = b  <=>  (R A C) (C^-1 x) = R b, with one step of iterative refinement: the fields
// whose rows are small (a fines concentration near zero) then keep their own accuracy, which
// Newton needs to meet its per-field tolerance.
Eigen::VectorXd EquilibratedLU::solve(const Eigen::VectorXd& rhs) {
  const Eigen::VectorXd b = row_scale_.cwiseProduct(rhs);
  Eigen::VectorXd y = lu_.solve(b);
  y += lu_.solve(Eigen::VectorXd(b - scaled_ * y));
  return column_scale_.cwiseProduct(y);
}

}  // namespace suffusion::fem
