// The member templates of FreeEquationAssembler (free_equation_assembler.hpp). Include in
// sources compiled with OpenMP only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <exception>

#include "suffusion/assert.hpp"
#include "suffusion/fem/free_equation_assembler.hpp"

namespace suffusion::fem {

template <int Dofs>
void FreeEquationAssembler<Dofs>::build(const DofMap& dofs, const std::vector<std::array<int, Dofs>>& dofs_of_element) {
  const int equations = dofs.equations();
  std::vector<Eigen::Triplet<double>> couplings;
  couplings.reserve(dofs_of_element.size() * Dofs * Dofs);
  for (const auto& d : dofs_of_element) {
    for (const int i : d) {
      if (dofs.equation(i) < 0) continue;
      for (const int j : d) {
        if (dofs.equation(j) >= 0) couplings.emplace_back(dofs.equation(i), dofs.equation(j), 0.0);
      }
    }
  }
  pattern_.resize(equations, equations);
  pattern_.setFromTriplets(couplings.begin(), couplings.end());
  pattern_.makeCompressed();
  const auto* outer = pattern_.outerIndexPtr();
  const auto* inner = pattern_.innerIndexPtr();
  slots_.resize(dofs_of_element.size());
  for (std::size_t e = 0; e < dofs_of_element.size(); ++e) {
    const auto& d = dofs_of_element[e];
    for (int i = 0; i < Dofs; ++i) {
      const int row = dofs.equation(d[static_cast<std::size_t>(i)]);
      for (int j = 0; j < Dofs; ++j) {
        const int column = dofs.equation(d[static_cast<std::size_t>(j)]);
        int& slot = slots_[e][static_cast<std::size_t>(i * Dofs + j)];
        slot = -1;
        if (row < 0 || column < 0) continue;
        const auto* first = inner + outer[column];
        slot = static_cast<int>(std::lower_bound(first, inner + outer[column + 1], row) - inner);
        SUFFUSION_ASSERT(slot < outer[column + 1] && inner[slot] == row, "entry (%d, %d) of element %zu not in the pattern",
                         row, column, e);
      }
    }
  }
  numbering_ = dofs.numbering();
}

template <int Dofs>
template <class Kernel>
void FreeEquationAssembler<Dofs>::assemble(const DofMap& dofs, const std::vector<std::array<int, Dofs>>& dofs_of_element,
                                           int threads, const Eigen::VectorXd& scale, const Kernel& kernel,
                                           Eigen::VectorXd& residual, Eigen::VectorXd& magnitude,
                                           Eigen::SparseMatrix<double>& jacobian) {
  if (numbering_ != dofs.numbering() || slots_.size() != dofs_of_element.size()) build(dofs, dofs_of_element);
  const int equations = dofs.equations();
  const int elements = static_cast<int>(dofs_of_element.size());
  const auto parts = static_cast<std::size_t>(threads);
  const auto entries = static_cast<std::size_t>(pattern_.nonZeros());
  std::vector<Eigen::VectorXd> residual_part(parts, Eigen::VectorXd::Zero(equations));
  std::vector<Eigen::VectorXd> magnitude_part(parts, Eigen::VectorXd::Zero(equations));
  if (jacobian.nonZeros() != pattern_.nonZeros() || jacobian.rows() != equations) jacobian = pattern_;
  value_part_.resize(parts - 1);  // thread 0 adds into the Jacobian itself
  double* const values = jacobian.valuePtr();
  auto scale_of = [&](int row) { return scale.size() ? scale[row] : 1.0; };
  // The error of the lowest failing element, rethrown after the loop: exceptions must not
  // leave the parallel region, and the lowest makes the report independent of the threads.
  std::exception_ptr failure;
  int failed_element = elements;
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    double* own = values;
    if (t > 0) {
      value_part_[t - 1].assign(entries, 0.0);
      own = value_part_[t - 1].data();
    } else {
      std::fill(values, values + entries, 0.0);
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (int e = 0; e < elements; ++e) {
      decltype(kernel(e)) local;
      try {
        local = kernel(e);
      } catch (...) {
#pragma omp critical(suffusion_fem_assembly_failure)
        if (e < failed_element) {
          failed_element = e;
          failure = std::current_exception();
        }
        continue;
      }
      const auto& d = dofs_of_element[static_cast<std::size_t>(e)];
      const Slots& slot = slots_[static_cast<std::size_t>(e)];
      std::array<int, Dofs> row;
      std::array<double, Dofs> row_scale;
      for (int i = 0; i < Dofs; ++i) {
        const auto k = static_cast<std::size_t>(i);
        row[k] = dofs.equation(d[k]);
        row_scale[k] = row[k] >= 0 ? scale_of(row[k]) : 0.0;
      }
      for (int i = 0; i < Dofs; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (row[k] < 0) continue;
        residual_part[t][row[k]] += local.residual[i];
        magnitude_part[t][row[k]] += local.magnitude[i];
        for (int j = 0; j < Dofs; ++j) {
          const int place = slot[static_cast<std::size_t>(i * Dofs + j)];
          if (place >= 0) own[place] += local.jacobian(i, j) * row_scale[k] * row_scale[static_cast<std::size_t>(j)];
        }
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  residual = residual_part[0];
  magnitude = magnitude_part[0];
  for (std::size_t t = 1; t < parts; ++t) {
    residual += residual_part[t];
    magnitude += magnitude_part[t];
    const double* other = value_part_[t - 1].data();
    for (std::size_t k = 0; k < entries; ++k) values[k] += other[k];
  }
}

}  // namespace suffusion::fem
