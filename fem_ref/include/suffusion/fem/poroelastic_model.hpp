// A plane-strain Biot consolidation problem on a mesh: constraints and loads on named
// groups, backward-Euler steps solved by Newton's method on the assembled system (elements
// in parallel with OpenMP, sparse direct solves: mixed_system_solver.hpp). A step of dt = 0
// gives the undrained response to the loads applied since the last step. Apply a sudden load with such a step before the
// drained boundaries are fixed: at t = 0+ the water has had no time to leave, and a pressure
// forced to zero there makes the mixed element oscillate next to that boundary.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <stdexcept>
#include <string>

#include "suffusion/fem/dof_map.hpp"
#include "suffusion/fem/free_equation_assembler.hpp"
#include "suffusion/fem/mesh.hpp"
#include "suffusion/fem/mixed_system_solver.hpp"
#include "suffusion/fem/poroelastic_element.hpp"

namespace suffusion::fem {

// Newton converges when, for each field (displacement rows in N/m, pressure rows in m^2 per
// step), the largest residual is at most relative_tolerance times the largest sum of the
// magnitudes of the terms that make up a row: a scale of each field's own, so that forces and
// volumes are not compared with each other.
struct NewtonSettings {
  int max_iterations = 10;
  double relative_tolerance = 1e-9;
};

struct StepReport {
  int iterations = 0;               // linear solves
  double displacement_residual = 0.0;  // final, over its scale
  double pressure_residual = 0.0;      // final, over its scale
  double assembly_s = 0.0;             // wall time of the step's assemblies
  double solve_s = 0.0;                // ... and of its factorisations and solves
};

// A step whose Newton iterations did not converge; the model keeps its last state.
struct NewtonDivergence : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class PoroelasticModel {
 public:
  PoroelasticModel(Mesh mesh, const PoroelasticMaterial& material, int threads = 1);

  const Mesh& mesh() const { return mesh_; }
  const DofMap& dofs() const { return dofs_; }
  const PoroelasticMaterial& material() const { return material_; }

  // Constraints (before the first step). prescribe() fixes one dof to a value.
  void prescribe(int dof, double value);
  void fix_displacement(const std::string& node_group, int component, double value_m = 0.0);
  void fix_pressure(const std::string& node_group, double value_Pa = 0.0);  // drained boundary
  // The group's `component` displacements move as one (a smooth rigid plate).
  void tie_displacement(const std::string& node_group, int component);

  // Loads: added to the external forces, held from the next step on.
  void add_traction(const std::string& edge_group, const Eigen::Vector2d& traction_Pa);  // per unit area
  void add_nodal_force(int dof, double force_N_m);  // per unit thickness
  // A body force [N/m^3] and a fluid source [m^3 of water per m^3 and s] over the whole mesh,
  // integrated with the element's Gauss rule (gravity; manufactured solutions).
  void add_body_force(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& force_N_m3);
  void add_fluid_source(const std::function<double(const Eigen::Vector2d&)>& source_1_s);
  // The effective stress before any displacement (tension positive, Voigt xx, yy, xy), at each
  // Gauss point from its position: a geostatic state in equilibrium with gravity.
  void set_initial_effective_stress(const std::function<Eigen::Vector3d(const Eigen::Vector2d&)>& stress_Pa);

  StepReport step(double dt_s, const NewtonSettings& newton = {});

  double time_s() const { return time_s_; }
  const Eigen::VectorXd& unknowns() const { return now_; }
  // The Jacobian on the free equations as last assembled, its pressure rows and columns
  // multiplied by the constrained modulus (benchmarks of the linear solvers).
  const Eigen::SparseMatrix<double>& jacobian() const { return jacobian_; }
  double displacement_m(int node, int component) const { return now_[dofs_.displacement(node, component)]; }
  double pressure_Pa(int node) const { return now_[dofs_.pressure(node)]; }
  // Stress at the centre of an element.
  PointStress centre_stress(int element) const;
  // The resultant of the external forces on a dof (a tied plate's load acts on any of its dofs).
  double external_force_N_m(int dof) const { return external_[dof]; }

 private:
  ElementVector gather(const Eigen::VectorXd& values, int element) const;
  ElementCoordinates coordinates(int element) const;
  // The residual of the free equations and the magnitude sums that scale it; the Jacobian.
  void assemble(double dt_s, Eigen::VectorXd& residual, Eigen::VectorXd& magnitude);
  StepReport measure(const Eigen::VectorXd& residual, const Eigen::VectorXd& magnitude) const;
  void number_equations();

  Mesh mesh_;
  PoroelasticMaterial material_;
  DofMap dofs_;
  int threads_;
  std::vector<std::array<int, element_dofs>> element_dofs_;
  Eigen::VectorXd now_, old_, external_;
  std::vector<GaussPointStresses> initial_stress_;  // per element; empty: none
  Eigen::VectorXd source_;  // fluid sources [m^2/s per unit thickness]; their step volume is dt times this
  // Pressure rows and columns of the Jacobian are multiplied by the constrained modulus: the
  // blocks then share one magnitude, without which the undrained saddle-point system is
  // singular in double precision beyond some 2000 elements (condition 1e16 at 12 x 12
  // elements unscaled, 1e3 scaled).
  Eigen::VectorXd equation_scale_;
  FreeEquationAssembler<element_dofs> assembler_;
  Eigen::SparseMatrix<double> jacobian_;
  MixedSystemSolver solver_;
  bool pattern_analysed_ = false;  // false: number_equations() before the next step
  double time_s_ = 0.0;
};

}  // namespace suffusion::fem
