// What every model on a mesh of mixed elements shares: the nodes of an element, the loads on
// boundary groups and over the body, and the parallel assembly of the element systems into
// the free equations (fixed dofs have none: DofMap).
#pragma once

#include <omp.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "suffusion/fem/dof_map.hpp"
#include "suffusion/fem/mesh.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {

NodeCoordinates element_coordinates(const Mesh& mesh, int element);

// Consistent nodal forces [N/m] of a uniform traction [Pa] on an edge group, and of a body
// force [N/m^3] over the whole mesh (the elements' 3 x 3 rule), added to `external`.
void add_traction_forces(const Mesh& mesh, const DofMap& dofs, const std::string& edge_group,
                         const Eigen::Vector2d& traction_Pa, Eigen::VectorXd& external);
void add_body_forces(const Mesh& mesh, const DofMap& dofs,
                     const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& force_N_m3,
                     Eigen::VectorXd& external);

// Sums the element systems kernel(e) (members residual, magnitude, jacobian of size Dofs) into
// the free equations, elements in parallel: each thread sums its own vectors and triplets,
// merged afterwards in thread order (deterministic for a fixed thread count). Entry (i, j) of
// the Jacobian is multiplied by scale[i] scale[j] (empty: 1). An element that throws (one
// inverted by a Newton step) is reported after the parallel loop as std::runtime_error with
// the element's message.
template <int Dofs, class Kernel>
void assemble_free_equations(const DofMap& dofs, const std::vector<std::array<int, Dofs>>& dofs_of_element, int threads,
                             const Eigen::VectorXd& scale, const Kernel& kernel, Eigen::VectorXd& residual,
                             Eigen::VectorXd& magnitude, Eigen::SparseMatrix<double>& jacobian) {
  const int equations = dofs.equations();
  const int elements = static_cast<int>(dofs_of_element.size());
  const auto parts = static_cast<std::size_t>(threads);
  std::vector<Eigen::VectorXd> residual_part(parts, Eigen::VectorXd::Zero(equations));
  std::vector<Eigen::VectorXd> magnitude_part(parts, Eigen::VectorXd::Zero(equations));
  std::vector<std::vector<Eigen::Triplet<double>>> triplets(parts);
  auto scale_of = [&](int row) { return scale.size() ? scale[row] : 1.0; };
  std::string failure;  // the first element error; exceptions must not leave the parallel region
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    triplets[t].reserve(static_cast<std::size_t>(elements / threads + 1) * Dofs * Dofs);
#pragma omp for schedule(static)
    for (int e = 0; e < elements; ++e) {
      decltype(kernel(e)) local;
      try {
        local = kernel(e);
      } catch (const std::exception& error) {
#pragma omp critical(suffusion_fem_assembly_failure)
        if (failure.empty()) failure = "element " + std::to_string(e) + ": " + error.what();
        continue;
      }
      const auto& d = dofs_of_element[static_cast<std::size_t>(e)];
      for (int i = 0; i < Dofs; ++i) {
        const int row = dofs.equation(d[static_cast<std::size_t>(i)]);
        if (row < 0) continue;
        residual_part[t][row] += local.residual[i];
        magnitude_part[t][row] += local.magnitude[i];
        for (int j = 0; j < Dofs; ++j) {
          const int column = dofs.equation(d[static_cast<std::size_t>(j)]);
          if (column >= 0 && local.jacobian(i, j) != 0.0) {
            triplets[t].emplace_back(row, column, local.jacobian(i, j) * scale_of(row) * scale_of(column));
          }
        }
      }
    }
  }
  if (!failure.empty()) throw std::runtime_error(failure);
  residual = Eigen::VectorXd::Zero(equations);
  magnitude = Eigen::VectorXd::Zero(equations);
  std::size_t count = 0;
  for (std::size_t t = 0; t < parts; ++t) {
    residual += residual_part[t];
    magnitude += magnitude_part[t];
    count += triplets[t].size();
  }
  std::vector<Eigen::Triplet<double>> all;
  all.reserve(count);
  for (auto& part : triplets) all.insert(all.end(), part.begin(), part.end());
  jacobian.resize(equations, equations);
  jacobian.setFromTriplets(all.begin(), all.end());
}

}  // namespace suffusion::fem
