// Random sparse matrices for the linear solvers' tests: about `per_row` off-diagonal entries of
// [-1, 1] a row within `band` columns of the diagonal (local, as a mesh's matrices are),
// symmetric on request, and the diagonal that `diagonal` draws.
#pragma once

#include <Eigen/SparseCore>
#include <algorithm>
#include <functional>
#include <random>
#include <vector>

namespace suffusion::test {

inline Eigen::SparseMatrix<double> random_local_matrix(int n, int per_row, int band, bool symmetric, unsigned seed,
                                                       const std::function<double(std::mt19937&)>& diagonal) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> offset(-band, band);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, diagonal(rng));
    for (int k = 0; k < per_row; ++k) {
      const int j = std::clamp(i + offset(rng), 0, n - 1);
      const double a = value(rng);
      entries.emplace_back(i, j, a);
      if (symmetric) entries.emplace_back(j, i, a);
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace suffusion::test
