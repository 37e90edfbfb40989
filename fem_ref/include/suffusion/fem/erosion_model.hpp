// The coupled seepage-erosion-deformation problem of thesis §7.2-7.4 on a mesh of five-field
// elements (erosion_element.hpp): constraints and loads on named groups, a fines outflow
// boundary, backward-Euler steps solved by Newton's method with a backtracking line search,
// and adaptive time steps that cut back when a step fails and grow after easy ones.
//
// With suffusion strains enabled, erosion also deforms the skeleton: after each converged step
// the critical-state model of the predictor gives, at every Gauss point, the strains at
// constant stress that the step's change of void ratio and fines content causes (thesis
// Eqs 6.41-6.43: the critical state line falls with f_c, the peak strength with it, and the
// mobilised shear strain grows), applied as an eigenstrain over the next step (explicit, so
// Newton's Jacobian holds the skeleton's tangent only); a point whose stress ratio has reached
// the peak strength has failed, and its increment is not applied but counted (failed_points).
// The skeleton's tangent is linear elasticity's, or with enable_critical_state_skeleton the
// critical-state model's at each point's state (erosion_element.hpp, SkeletonPoint); then a
// point's stress that ends a step beyond its peak strength is held to it (counted as failed
// too), and the next step's equilibrium sheds the excess to its neighbours. Every point sums
// its equivalent plastic shear strain (the strain its elastic moduli do not recover).
//
// A step fails, and the model keeps its last converged state, when Newton does not converge
// (NewtonDivergence), when an element inverts at the step's start (InvertedElement; in the line
// search it halves the step length instead) or when the converged state leaves the physical
// range (ErosionStateError: a porosity outside (0, 1) or a fluidised-fines concentration below
// -concentration_floor times the largest); the messages name the time, the last two the element.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "suffusion/fem/dof_map.hpp"
#include "suffusion/fem/erosion_element.hpp"
#include "suffusion/fem/free_equation_assembler.hpp"
#include "suffusion/fem/gmres.hpp"
#include "suffusion/fem/inverted_element.hpp"
#include "suffusion/fem/mesh.hpp"
#include "suffusion/fem/mumps_lu.hpp"
#include "suffusion/fem/poroelastic_model.hpp"
#include "suffusion/predictor/critical_state.hpp"

namespace suffusion::fem {

struct ErosionNewtonSettings {
  int max_iterations = 15;
  // Per field (u, p_w, phi, c, q): largest residual over the largest row magnitude. The
  // fines budget is exact up to the phi and c residuals: 1e-11 keeps it within 1e-8.
  double relative_tolerance = 1e-11;
  int line_search_halvings = 6;      // step lengths 1, 1/2, ..., 1/64
  // c >= -floor max(c) is accepted: a Galerkin undershoot of a thousandth of the peak is
  // round-off of the method, a larger one a mesh too coarse for the dispersion.
  double concentration_floor = 1e-3;
  // Called after every Newton iteration with its number and the largest residual over scale
  // (the progress of long steps); empty: not called.
  std::function<void(int iteration, double residual)> on_iteration;
  // The Newton systems are solved by GMRES on the row-equilibrated Jacobian, preconditioned by
  // the last factorisation (gmres.hpp), which is kept over iterations and steps: a sparse LU
  // costs 15-30 times a solve with it, and the Jacobian changes little from one iteration or
  // step to the next. It is renewed, and the system solved with it, when GMRES does not reach
  // krylov.relative_tolerance (relaxed in Newton's last iterations to what lands 1000 times
  // below relative_tolerance) within krylov.max_iterations; a solve that took more than
  // refactorise_after iterations renews it for the next. krylov.max_iterations = 0: a
  // factorisation at every iteration (Newton with a direct solve).
  GmresSettings krylov{30, 20, 1e-8};
  int refactorise_after = 12;
};

inline constexpr int erosion_fields = 5;  // u, p_w, phi, c, q: fields of the convergence test
const char* erosion_field_name(int field);

struct ErosionStepReport {
  int iterations = 0;        // linear solves
  int line_search_cuts = 0;  // step halvings over all iterations
  int factorisations = 0;    // of the Jacobian (the other iterations solved by GMRES)
  int krylov_iterations = 0; // of GMRES over all iterations
  std::array<double, erosion_fields> residual{};  // final, over each field's scale
  double assembly_s = 0.0;
  double solve_s = 0.0;
};

struct ErosionStateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The fines of the whole body per unit thickness [m^2]: what the discrete equations conserve.
struct FinesBudget {
  double initial_m2 = 0.0;     // int f_c0 (1 - phi_0)
  double attached_m2 = 0.0;    // still part of the skeleton
  double fluidised_m2 = 0.0;   // suspended in the pore water
  double discharged_m2 = 0.0;  // left through the outflow boundary
  double relative_error() const {
    return (attached_m2 + fluidised_m2 + discharged_m2 - initial_m2) / initial_m2;
  }
};

// Initial effective stress at a point (tension positive): the in-plane Voigt components and
// the out-of-plane normal stress, which enters the mean effective stress of the erosion law.
struct InitialStress {
  Eigen::Vector3d in_plane_Pa;
  double out_of_plane_Pa;
};

class ErosionModel {
 public:
  ErosionModel(Mesh mesh, const ErosionMaterial& material, int threads = 1);

  const Mesh& mesh() const { return mesh_; }
  const DofMap& dofs() const { return dofs_; }
  const ErosionMaterial& material() const { return material_; }

  // Constraints (before the first step).
  void fix_displacement(const std::string& node_group, int component, double value_m = 0.0);
  // A fixed displacement moved to value_m over the next step (a loading path; fix_displacement
  // first): the step sees the change, where fix_displacement sets the state.
  void prescribe_displacement(const std::string& node_group, int component, double value_m);
  void fix_pressure(const std::string& node_group, double value_Pa = 0.0);
  // A fixed pressure moved to value_Pa over the next step (a head history; fix_pressure first).
  void prescribe_pressure(const std::string& node_group, double value_Pa);
  // Loads, held from the next step on.
  void add_traction(const std::string& edge_group, const Eigen::Vector2d& traction_Pa);
  void add_body_force(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& force_N_m3);
  // Element sides through which fluidised fines leave with the outflowing water.
  void set_fines_outflow(const std::string& edge_group);
  void set_initial_effective_stress(const std::function<InitialStress(const Eigen::Vector2d&)>& stress);

  void enable_suffusion_strains(const CriticalStateParams& params);
  // The skeleton's response to loading by the critical-state model (thesis Eqs 6.31-6.39) at
  // every Gauss point instead of linear elasticity: the tangent at each point's state at the
  // start of every step (critical_state_skeleton.hpp).
  void enable_critical_state_skeleton(const CriticalStateParams& params);

  ErosionStepReport step(double dt_s, const ErosionNewtonSettings& newton = {});
  // The next Newton iteration factorises its Jacobian afresh. After a checkpoint: the run
  // resumed from it has no factorisation to reuse, and so that it repeats the uninterrupted run
  // bit for bit, neither may the uninterrupted run (restore() forgets it too).
  void forget_factorisation() { factorised_numbering_ = -1; }

  double time_s() const { return time_s_; }
  const Eigen::VectorXd& unknowns() const { return now_; }
  // Continues a stored run: its time, unknowns and the fines discharged so far.
  void restore(double time_s, const Eigen::VectorXd& unknowns, double discharged_m2);
  double value(int node, ErosionField field) const { return now_[dofs_.corner(node, field)]; }
  double displacement_m(int node, int component) const { return now_[dofs_.displacement(node, component)]; }
  ErosionPointFields point_fields(int element, const Eigen::Vector2d& xi) const;
  // The effective stress at Gauss point g after the last converged step (tension positive).
  PointStressState effective_stress(int element, int g) const;
  FinesBudget fines() const;
  // The equivalent shear strain sqrt(2/3 e : e) (e the strain deviator, plane strain) of the
  // displacement since `reference` (unknowns of an earlier state) at a reference point.
  double shear_strain(int element, const Eigen::Vector2d& xi, const Eigen::VectorXd& reference) const;
  // The accumulated equivalent shear strain of erosion (sum of |d eps_d|) at Gauss point g.
  double suffusion_shear_strain(int element, int g) const;
  // The accumulated equivalent plastic shear strain at Gauss point g: of the strain less its
  // elastic part in every step (erosion's strains and the skeleton's plastic flow).
  double plastic_shear_strain(int element, int g) const;
  // Gauss points whose suffusion strain could not be applied since the start (failed soil).
  long failed_points() const { return failed_points_; }
  // Per Gauss point, its SkeletonPoint and its history (void ratio, fines content and suffusion
  // shear strain at the last erosion, plastic shear strain), from one list of the fields that
  // also restores them; for restarts (restore_point_history after restore()).
  std::vector<double> point_history() const;
  void restore_point_history(const std::vector<double>& history, long failed_points);
  // The Jacobian of the free equations as last assembled (benchmarks of the linear solvers).
  const Eigen::SparseMatrix<double>& jacobian() const { return jacobian_; }

 private:
  ErosionVector gather(const Eigen::VectorXd& values, int element) const;
  void assemble(double dt_s, Eigen::VectorXd& residual, Eigen::VectorXd& magnitude);
  std::array<double, erosion_fields> measure(const Eigen::VectorXd& residual, const Eigen::VectorXd& magnitude) const;
  void check_state(const ErosionNewtonSettings& newton) const;
  // J dx = -r by GMRES preconditioned with the kept factorisation, or by a fresh one; merit:
  // the residual's largest field over its scale (Newton's test). false: the Jacobian is singular.
  bool newton_correction(const Eigen::VectorXd& residual, double merit, const ErosionNewtonSettings& newton,
                         ErosionStepReport& report, Eigen::VectorXd& correction);
  double discharge_rate_m2_s() const;
  struct PointHistory {
    double void_ratio, fines_content, shear_strain, plastic_shear_strain;
  };
  void update_skeleton();
  void update_tangents();  // every point's, from its state (enable_critical_state_skeleton)
  void set_tangent(SkeletonPoint& point, const ErosionPointFields& fields) const;
  Eigen::Vector3d suffusion_strain_increment(const PointStressState& stress, PointHistory& h, double void_ratio,
                                             double fines_content, bool& beyond_strength) const;
  bool hold_to_peak_strength(SkeletonPoint& point, double void_ratio, double fines_content) const;

  Mesh mesh_;
  ErosionMaterial material_;
  DofMap dofs_;
  int threads_;
  std::vector<std::array<int, erosion_element_dofs>> element_dofs_;
  std::vector<unsigned> outflow_sides_;  // per element
  std::vector<ErosionPointState> skeleton_;
  std::vector<std::array<PointHistory, 9>> history_;  // per element and Gauss point
  std::optional<CriticalStateParams> suffusion_params_, skeleton_params_;
  long failed_points_ = 0;
  Eigen::VectorXd now_, old_, external_;
  FreeEquationAssembler<erosion_element_dofs> assembler_;
  Eigen::SparseMatrix<double> jacobian_;
  MumpsLU solver_;
  long factorised_numbering_ = -1;  // the dof numbering solver_'s factorisation is of; -1: none
  double initial_fines_m2_ = 0.0;
  double discharged_m2_ = 0.0;
  double time_s_ = 0.0;
};

// Time steps that adapt to Newton's effort: after a failed step (NewtonDivergence,
// InvertedElement or ErosionStateError) the step is cut by `cut` and retried; after a step that needed at most
// `easy_iterations` it grows by `growth`, up to max_dt_s. A step below min_dt_s that fails
// ends the run with the last failure's message.
struct AdaptiveStepSettings {
  double initial_dt_s = 3600.0;
  double min_dt_s = 1.0;
  double max_dt_s = 86400.0;
  double growth = 1.5;
  double cut = 0.5;
  int easy_iterations = 4;
};

struct StepFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Advances the model to end_time_s (landing on it exactly), calling on_step after every
// converged step with the step taken and the one to take next (a checkpoint stores the
// latter, so that a resumed run steps as the uninterrupted one); returns the step size to
// continue with. before_step, if given, is called with the end time of every step tried (a
// boundary value that changes in time set for it). Throws StepFailure.
double advance(ErosionModel& model, double end_time_s, double dt_s, const AdaptiveStepSettings& steps,
               const ErosionNewtonSettings& newton,
               const std::function<void(const ErosionStepReport&, double dt_taken_s, double dt_next_s)>& on_step = {},
               const std::function<void(double step_end_s)>& before_step = {});

}  // namespace suffusion::fem
