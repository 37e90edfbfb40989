// The parallel assembly of element systems into the free equations. The member templates run
// in OpenMP and are in free_equation_assembler_impl.hpp, for the sources compiled with it.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "suffusion/fem/dof_map.hpp"

namespace suffusion::fem {

// Fixed dofs have no equation (DofMap). The
// Jacobian's pattern is every coupling of two free dofs of one element, built once per
// numbering of the equations together with the place of each element entry in the compressed
// values; an assembly then only adds into those places (each thread into its own copy of the
// values, summed in thread order: deterministic for a fixed thread count). The pattern holds
// entries that happen to be zero, so it stays the same from step to step and the solver's
// symbolic analysis is done once.
template <int Dofs>
class FreeEquationAssembler {
 public:
  // Sums kernel(e) (members residual, magnitude, jacobian of size Dofs) over the elements.
  // Entry (i, j) of the Jacobian is multiplied by scale[i] scale[j] (empty: 1). What kernel(e)
  // throws (InvertedElement, after a too long Newton step) is rethrown after the parallel loop,
  // that of the lowest such e; the kernel names its element.
  template <class Kernel>
  void assemble(const DofMap& dofs, const std::vector<std::array<int, Dofs>>& dofs_of_element, int threads,
                const Eigen::VectorXd& scale, const Kernel& kernel, Eigen::VectorXd& residual,
                Eigen::VectorXd& magnitude, Eigen::SparseMatrix<double>& jacobian);

 private:
  using Slots = std::array<int, Dofs * Dofs>;  // place in the values, -1 for a fixed dof
  void build(const DofMap& dofs, const std::vector<std::array<int, Dofs>>& dofs_of_element);

  long numbering_ = -1;
  Eigen::SparseMatrix<double> pattern_;
  std::vector<Slots> slots_;
  std::vector<std::vector<double>> value_part_;  // the values of threads 1, 2, ...: kept between assemblies
};

}  // namespace suffusion::fem
