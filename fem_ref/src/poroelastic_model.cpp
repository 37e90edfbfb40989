#include "suffusion/fem/poroelastic_model.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "suffusion/common/format.hpp"
#include "suffusion/fem/assembly.hpp"
#include "suffusion/fem/free_equation_assembler_impl.hpp"
#include "suffusion/fem/inverted_element.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {

PoroelasticModel::PoroelasticModel(Mesh mesh, const PoroelasticMaterial& material, int threads)
    : mesh_(std::move(mesh)), material_(material), dofs_(mesh_), threads_(threads) {
  check_mesh(mesh_);
  if (threads_ < 1) throw std::invalid_argument("poroelastic model: threads = " + std::to_string(threads_) + "; accepted >= 1");
  if (!(material_.young_modulus_Pa > 0.0) || !(material_.poisson_ratio > -1.0 && material_.poisson_ratio < 0.5) ||
      !(material_.hydraulic_conductivity_m_s >= 0.0) || !(material_.storage_1_Pa >= 0.0)) {
    throw std::invalid_argument("poroelastic model: E = " + format_number(material_.young_modulus_Pa) + " Pa, nu = " +
                                format_number(material_.poisson_ratio) + ", hydraulic conductivity = " +
                                format_number(material_.hydraulic_conductivity_m_s) + " m/s, storage = " +
                                format_number(material_.storage_1_Pa) +
                                " 1/Pa; accepted E > 0, -1 < nu < 0.5, hydraulic conductivity >= 0, storage >= 0");
  }
  element_dofs_.resize(mesh_.element_count());
  for (std::size_t e = 0; e < mesh_.element_count(); ++e) {
    const auto& element = mesh_.elements[e];
    auto& d = element_dofs_[e];
    for (std::size_t a = 0; a < 8; ++a) {
      d[2 * a] = dofs_.displacement(element[a], 0);
      d[2 * a + 1] = dofs_.displacement(element[a], 1);
    }
    for (std::size_t a = 0; a < 4; ++a) d[16 + a] = dofs_.pressure(element[a]);
  }
  now_ = Eigen::VectorXd::Zero(dofs_.size());
  old_ = now_;
  external_ = now_;
  source_ = now_;
}

void PoroelasticModel::prescribe(int dof, double value) {
  dofs_.fix(dof, value);
  now_[dof] = value;
  old_[dof] = value;
  pattern_analysed_ = false;
}

void PoroelasticModel::fix_displacement(const std::string& node_group, int component, double value_m) {
  for (const int n : mesh_.node_group(node_group)) prescribe(dofs_.displacement(n, component), value_m);
}

void PoroelasticModel::fix_pressure(const std::string& node_group, double value_Pa) {
  const std::vector<bool> corner = mesh_.corner_nodes();
  for (const int n : mesh_.node_group(node_group)) {
    if (corner[static_cast<std::size_t>(n)]) prescribe(dofs_.pressure(n), value_Pa);
  }
}

void PoroelasticModel::tie_displacement(const std::string& node_group, int component) {
  std::vector<int> tied;
  for (const int n : mesh_.node_group(node_group)) tied.push_back(dofs_.displacement(n, component));
  dofs_.tie(tied);
  pattern_analysed_ = false;
}

void PoroelasticModel::add_traction(const std::string& edge_group, const Eigen::Vector2d& traction_Pa) {
  add_traction_forces(mesh_, dofs_, edge_group, traction_Pa, external_);
}

void PoroelasticModel::add_nodal_force(int dof, double force_N_m) { external_[dof] += force_N_m; }

void PoroelasticModel::add_body_force(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& force_N_m3) {
  add_body_forces(mesh_, dofs_, force_N_m3, external_);
}

void PoroelasticModel::set_initial_effective_stress(
    const std::function<Eigen::Vector3d(const Eigen::Vector2d&)>& stress_Pa) {
  initial_stress_.resize(mesh_.element_count());
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const ElementCoordinates x = coordinates(e);
    for (std::size_t k = 0; k < points.size(); ++k) {
      initial_stress_[static_cast<std::size_t>(e)][k] = stress_Pa(mapped_position(x, points[k].xi));
    }
  }
}

void PoroelasticModel::add_fluid_source(const std::function<double(const Eigen::Vector2d&)>& source_1_s) {
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const ElementCoordinates x = coordinates(e);
    const auto& d = element_dofs_[static_cast<std::size_t>(e)];
    for (const QuadraturePoint& q : gauss_square(3)) {
      const double w = q.weight * jacobian_determinant(x, q.xi);
      const double s = source_1_s(mapped_position(x, q.xi));
      const Vector4 Np = bilinear4(q.xi);
      for (std::size_t a = 0; a < 4; ++a) source_[d[16 + a]] += w * Np[static_cast<Eigen::Index>(a)] * s;
    }
  }
}

ElementVector PoroelasticModel::gather(const Eigen::VectorXd& values, int element) const {
  ElementVector v;
  const auto& d = element_dofs_[static_cast<std::size_t>(element)];
  for (int k = 0; k < element_dofs; ++k) v[k] = values[d[static_cast<std::size_t>(k)]];
  return v;
}

ElementCoordinates PoroelasticModel::coordinates(int element) const { return element_coordinates(mesh_, element); }

void PoroelasticModel::assemble(double dt_s, Eigen::VectorXd& residual, Eigen::VectorXd& magnitude) {
  assembler_.assemble(
      dofs_, element_dofs_, threads_, equation_scale_,
      [&](int e) {
        try {
          return poroelastic_element(coordinates(e), material_, gather(now_, e), gather(old_, e), dt_s,
                                     initial_stress_.empty() ? nullptr : &initial_stress_[static_cast<std::size_t>(e)]);
        } catch (const InvertedElement& inverted) {
          throw inverted.located(e, time_s_);
        }
      },
      residual, magnitude, jacobian_);
  for (int k = 0; k < dofs_.size(); ++k) {
    const int row = dofs_.equation(k);
    if (row < 0) continue;
    // Pressure rows are volumes per step: a source adds dt times its rate.
    const double load = external_[k] + dt_s * source_[k];
    residual[row] -= load;
    magnitude[row] += std::abs(load);
  }
}

StepReport PoroelasticModel::measure(const Eigen::VectorXd& residual, const Eigen::VectorXd& magnitude) const {
  double largest[2] = {0.0, 0.0}, scale[2] = {0.0, 0.0};
  for (int k = 0; k < dofs_.size(); ++k) {
    const int row = dofs_.equation(k);
    if (row < 0) continue;
    const int field = k < 2 * dofs_.nodes() ? 0 : 1;
    largest[field] = std::max(largest[field], std::abs(residual[row]));
    scale[field] = std::max(scale[field], magnitude[row]);
  }
  StepReport r;
  r.displacement_residual = scale[0] > 0.0 ? largest[0] / scale[0] : 0.0;
  r.pressure_residual = scale[1] > 0.0 ? largest[1] / scale[1] : 0.0;
  return r;
}

// After a change of the constraints: the equations' numbering, the scale of the pressure
// equations and their signs for the solver.
void PoroelasticModel::number_equations() {
  equation_scale_ = Eigen::VectorXd::Ones(dofs_.equations());
  Eigen::VectorXd signs = equation_scale_;
  for (int k = 2 * dofs_.nodes(); k < dofs_.size(); ++k) {
    const int row = dofs_.equation(k);
    if (row < 0) continue;
    equation_scale_[row] = material_.constrained_modulus_Pa();
    signs[row] = -1.0;
  }
  solver_.set_equation_signs(signs);
  pattern_analysed_ = true;
}

StepReport PoroelasticModel::step(double dt_s, const NewtonSettings& newton) {
  if (!(dt_s >= 0.0)) throw std::invalid_argument("poroelastic step: dt = " + format_number(dt_s) + " s; accepted >= 0 s");
  if (!pattern_analysed_) number_equations();  // before the parallel assembly reads them
  const Eigen::VectorXd start = now_;
  Eigen::VectorXd residual, magnitude;
  using clock = std::chrono::steady_clock;
  double assembly_s = 0.0, solve_s = 0.0;
  for (int iteration = 0;; ++iteration) {
    const auto assembly_start = clock::now();
    assemble(dt_s, residual, magnitude);
    assembly_s += std::chrono::duration<double>(clock::now() - assembly_start).count();
    StepReport report = measure(residual, magnitude);
    report.iterations = iteration;
    report.assembly_s = assembly_s;
    report.solve_s = solve_s;
    if (std::max(report.displacement_residual, report.pressure_residual) <= newton.relative_tolerance) {
      old_ = now_;
      time_s_ += dt_s;
      return report;
    }
    if (iteration == newton.max_iterations) {
      now_ = start;
      throw NewtonDivergence("poroelastic step at t = " + std::to_string(time_s_) + " s, dt = " + std::to_string(dt_s) +
                             " s: after " + std::to_string(iteration) + " Newton iterations the residual is " +
                             std::to_string(report.displacement_residual) + " (displacement) and " +
                             std::to_string(report.pressure_residual) + " (pressure) of its scale; accepted: <= " +
                             std::to_string(newton.relative_tolerance));
    }
    const auto solve_start = clock::now();
    if (!solver_.factorize(jacobian_)) {
      now_ = start;
      throw NewtonDivergence("poroelastic step at t = " + std::to_string(time_s_) + " s, dt = " + std::to_string(dt_s) +
                             " s: the Jacobian of " + std::to_string(jacobian_.rows()) +
                             " equations is singular (a body free to move?)");
    }
    const Eigen::VectorXd rhs = -residual.cwiseProduct(equation_scale_);
    const Eigen::VectorXd correction = solver_.solve(rhs).cwiseProduct(equation_scale_);
    solve_s += std::chrono::duration<double>(clock::now() - solve_start).count();
    for (int k = 0; k < dofs_.size(); ++k) {
      const int row = dofs_.equation(k);
      if (row >= 0) now_[k] += correction[row];
    }
  }
}

PointStress PoroelasticModel::centre_stress(int element) const {
  PointStress s = element_stress(coordinates(element), material_, gather(now_, element), Eigen::Vector2d::Zero());
  if (!initial_stress_.empty()) {
    constexpr std::size_t centre = 4;  // the middle point of the 3 x 3 rule
    s.effective_Pa += initial_stress_[static_cast<std::size_t>(element)][centre];
    s.total_Pa += initial_stress_[static_cast<std::size_t>(element)][centre];
  }
  return s;
}

}  // namespace suffusion::fem
