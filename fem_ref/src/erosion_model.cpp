#include "suffusion/fem/erosion_model.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <span>
#include <sstream>

#include "suffusion/common/format.hpp"
#include "suffusion/fem/assembly.hpp"
#include "suffusion/fem/free_equation_assembler_impl.hpp"
#include "suffusion/fem/critical_state_skeleton.hpp"
#include "suffusion/fem/element_geometry.hpp"
#include "suffusion/fem/inverted_element.hpp"
#include "suffusion/predictor/critical_state_tensor.hpp"

namespace suffusion::fem {

const char* erosion_field_name(int field) {
  static const char* names[erosion_fields] = {"displacement", "pore pressure", "porosity", "concentration", "flux"};
  return names[field];
}

namespace {

// Field of a dof for the convergence test: u, p_w, phi, c, then both flux components as one.
int convergence_field(const DofMap& dofs, int dof) { return std::min(dofs.field_of(dof), erosion_fields - 1); }

std::string at_time(double time_s) {
  std::ostringstream s;
  s << "t = " << time_s << " s (" << time_s / 86400.0 << " d)";
  return s.str();
}

}  // namespace

ErosionModel::ErosionModel(Mesh mesh, const ErosionMaterial& material, int threads)
    : mesh_(std::move(mesh)), material_(material), dofs_(mesh_, erosion_corner_fields), threads_(threads) {
  check_mesh(mesh_);
  if (threads_ < 1) throw std::invalid_argument("erosion model: threads = " + std::to_string(threads_) + "; accepted >= 1");
  if (!material_.skeleton.valid()) {
    throw std::invalid_argument("erosion model: E = " + format_number(material_.skeleton.young_modulus_Pa) + " Pa, nu = " +
                                format_number(material_.skeleton.poisson_ratio) + "; accepted E > 0 and -1 < nu < 0.5");
  }
  for (const ParameterCheck& problem : {check(material_.permeability), check(material_.erosion)}) {
    if (!problem) continue;
    char message[256];
    format_problem(*problem, message, sizeof message);
    throw std::invalid_argument(std::string("erosion model: ") + message);
  }
  if (!(material_.erosion.velocity_exponent >= 1.0)) {
    throw std::invalid_argument("erosion model: erosion velocity exponent a_e = " +
                                format_number(material_.erosion.velocity_exponent) +
                                "; accepted >= 1 (its Jacobian is infinite at q = 0 below 1)");
  }
  if (!(material_.initial_porosity > 0.0 && material_.initial_porosity < 1.0) ||
      !(material_.initial_fines_content >= 0.0 && material_.initial_fines_content < 1.0)) {
    throw std::invalid_argument("erosion model: initial porosity " + format_number(material_.initial_porosity) +
                                ", initial fines content " + format_number(material_.initial_fines_content) +
                                "; accepted 0 < initial porosity < 1 and 0 <= initial fines content < 1");
  }
  if (!(material_.solid_density_kg_m3 > 0.0 && material_.fluid_density_kg_m3 > 0.0 && material_.gravity_m_s2 > 0.0 &&
        material_.fines_dispersion_m2_s >= 0.0)) {
    throw std::invalid_argument("erosion model: densities " + format_number(material_.solid_density_kg_m3) + " and " +
                                format_number(material_.fluid_density_kg_m3) + " kg/m^3, gravity " +
                                format_number(material_.gravity_m_s2) + " m/s^2, fines dispersion " +
                                format_number(material_.fines_dispersion_m2_s) +
                                " m^2/s; accepted densities > 0, gravity > 0, fines dispersion >= 0");
  }
  const auto elements = mesh_.element_count();
  element_dofs_.resize(elements);
  for (std::size_t e = 0; e < elements; ++e) {
    const auto& element = mesh_.elements[e];
    auto& d = element_dofs_[e];
    for (std::size_t a = 0; a < 8; ++a) {
      d[2 * a] = dofs_.displacement(element[a], 0);
      d[2 * a + 1] = dofs_.displacement(element[a], 1);
    }
    for (int a = 0; a < 4; ++a) {
      for (int f = 0; f < erosion_corner_fields; ++f) {
        d[static_cast<std::size_t>(erosion_dof(a, f))] = dofs_.corner(element[static_cast<std::size_t>(a)], f);
      }
    }
  }
  outflow_sides_.assign(elements, 0u);
  ErosionPointState at_rest;
  at_rest.fill(elastic_point(material_.skeleton));
  skeleton_.assign(elements, at_rest);
  const double initial_void_ratio = material_.initial_porosity / (1.0 - material_.initial_porosity);
  std::array<PointHistory, 9> start{};
  start.fill({initial_void_ratio, material_.initial_fines_content, 0.0, 0.0});
  history_.assign(elements, start);
  now_ = Eigen::VectorXd::Zero(dofs_.size());
  const std::vector<bool> corner = mesh_.corner_nodes();
  for (std::size_t n = 0; n < mesh_.node_count(); ++n) {
    if (corner[n]) now_[dofs_.corner(static_cast<int>(n), porosity)] = material_.initial_porosity;
  }
  old_ = now_;
  external_ = Eigen::VectorXd::Zero(dofs_.size());
  initial_fines_m2_ = fines().attached_m2;
}

void ErosionModel::fix_displacement(const std::string& node_group, int component, double value_m) {
  for (const int n : mesh_.node_group(node_group)) {
    const int dof = dofs_.displacement(n, component);
    dofs_.fix(dof, value_m);
    now_[dof] = old_[dof] = value_m;
  }
}

void ErosionModel::prescribe_displacement(const std::string& node_group, int component, double value_m) {
  for (const int n : mesh_.node_group(node_group)) {
    const int dof = dofs_.displacement(n, component);
    if (!dofs_.fixed(dof)) {
      throw std::invalid_argument("erosion model: displacement " + std::to_string(component) + " of node " +
                                  std::to_string(n) + " in '" + node_group + "' is not fixed; fix_displacement first");
    }
    dofs_.fix(dof, value_m);
    now_[dof] = value_m;
  }
}

void ErosionModel::fix_pressure(const std::string& node_group, double value_Pa) {
  const std::vector<bool> corner = mesh_.corner_nodes();
  for (const int n : mesh_.node_group(node_group)) {
    if (!corner[static_cast<std::size_t>(n)]) continue;
    const int dof = dofs_.pressure(n);
    dofs_.fix(dof, value_Pa);
    now_[dof] = old_[dof] = value_Pa;
  }
}

void ErosionModel::prescribe_pressure(const std::string& node_group, double value_Pa) {
  const std::vector<bool> corner = mesh_.corner_nodes();
  for (const int n : mesh_.node_group(node_group)) {
    if (!corner[static_cast<std::size_t>(n)]) continue;
    const int dof = dofs_.pressure(n);
    if (!dofs_.fixed(dof)) {
      throw std::invalid_argument("erosion model: the pressure of node " + std::to_string(n) + " in '" + node_group +
                                  "' is not fixed; fix_pressure first");
    }
    dofs_.fix(dof, value_Pa);
    now_[dof] = value_Pa;
  }
}

void ErosionModel::add_traction(const std::string& edge_group, const Eigen::Vector2d& traction_Pa) {
  add_traction_forces(mesh_, dofs_, edge_group, traction_Pa, external_);
}

void ErosionModel::add_body_force(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& force_N_m3) {
  add_body_forces(mesh_, dofs_, force_N_m3, external_);
}

void ErosionModel::set_fines_outflow(const std::string& edge_group) {
  for (const Edge& edge : mesh_.edge_group(edge_group)) {
    outflow_sides_[static_cast<std::size_t>(edge.element)] |= 1u << edge.side;
  }
}

void ErosionModel::set_initial_effective_stress(const std::function<InitialStress(const Eigen::Vector2d&)>& stress) {
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const NodeCoordinates x = element_coordinates(mesh_, e);
    ErosionPointState& state = skeleton_[static_cast<std::size_t>(e)];
    for (std::size_t k = 0; k < points.size(); ++k) {
      const InitialStress s = stress(mapped_position(x, points[k].xi));
      state[k].effective_stress_Pa = s.in_plane_Pa;
      state[k].out_of_plane_stress_Pa = s.out_of_plane_Pa;
      state[k].mean_stress_Pa = -(s.in_plane_Pa[0] + s.in_plane_Pa[1] + s.out_of_plane_Pa) / 3.0;
    }
  }
}

ErosionVector ErosionModel::gather(const Eigen::VectorXd& values, int element) const {
  ErosionVector v;
  const auto& d = element_dofs_[static_cast<std::size_t>(element)];
  for (int k = 0; k < erosion_element_dofs; ++k) v[k] = values[d[static_cast<std::size_t>(k)]];
  return v;
}

void ErosionModel::assemble(double dt_s, Eigen::VectorXd& residual, Eigen::VectorXd& magnitude) {
  assembler_.assemble(
      dofs_, element_dofs_, threads_, Eigen::VectorXd(),
      [&](int e) {
        const auto k = static_cast<std::size_t>(e);
        try {
          return erosion_element(element_coordinates(mesh_, e), material_, gather(now_, e), gather(old_, e), dt_s,
                                 skeleton_[k], outflow_sides_[k]);
        } catch (const InvertedElement& inverted) {
          throw inverted.located(e, time_s_);
        }
      },
      residual, magnitude, jacobian_);
  for (int k = 0; k < dofs_.size(); ++k) {
    const int row = dofs_.equation(k);
    if (row < 0) continue;
    residual[row] -= external_[k];
    magnitude[row] += std::abs(external_[k]);
  }
}

std::array<double, erosion_fields> ErosionModel::measure(const Eigen::VectorXd& residual,
                                                          const Eigen::VectorXd& magnitude) const {
  std::array<double, erosion_fields> largest{}, scale{}, out{};
  for (int k = 0; k < dofs_.size(); ++k) {
    const int row = dofs_.equation(k);
    if (row < 0) continue;
    const auto f = static_cast<std::size_t>(convergence_field(dofs_, k));
    largest[f] = std::max(largest[f], std::abs(residual[row]));
    scale[f] = std::max(scale[f], magnitude[row]);
  }
  for (std::size_t f = 0; f < out.size(); ++f) {
    out[f] = std::isfinite(largest[f]) ? (scale[f] > 0.0 ? largest[f] / scale[f] : 0.0) : HUGE_VAL;
  }
  return out;
}

void ErosionModel::check_state(const ErosionNewtonSettings& newton) const {
  double largest_c = 0.0;
  const std::vector<bool> corner = mesh_.corner_nodes();
  for (std::size_t n = 0; n < mesh_.node_count(); ++n) {
    if (corner[n]) largest_c = std::max(largest_c, value(static_cast<int>(n), concentration));
  }
  const double lowest_c = -newton.concentration_floor * largest_c;
  for (std::size_t e = 0; e < mesh_.element_count(); ++e) {
    for (int a = 0; a < 4; ++a) {
      const int node = mesh_.elements[e][static_cast<std::size_t>(a)];
      const double phi = value(node, porosity), c = value(node, concentration);
      if (!(phi > 0.0 && phi < 1.0)) {
        throw ErosionStateError("erosion model at " + at_time(time_s_) + ": porosity " + std::to_string(phi) +
                                " at node " + std::to_string(node) + " of element " + std::to_string(e) +
                                " left (0, 1)");
      }
      if (!(c >= lowest_c)) {
        throw ErosionStateError("erosion model at " + at_time(time_s_) + ": fluidised-fines concentration " +
                                std::to_string(c) + " at node " + std::to_string(node) + " of element " +
                                std::to_string(e) + " is negative (accepted >= " + std::to_string(lowest_c) +
                                ", " + std::to_string(newton.concentration_floor) + " of the largest)");
      }
    }
  }
}

bool ErosionModel::newton_correction(const Eigen::VectorXd& residual, double merit, const ErosionNewtonSettings& newton,
                                     ErosionStepReport& report, Eigen::VectorXd& correction) {
  if (newton.krylov.max_iterations > 0 && factorised_numbering_ == dofs_.numbering()) {
    // Each row over its largest entry: the fields' equations differ by orders of magnitude, and
    // GMRES' 2-norm would see the largest only.
    Eigen::VectorXd row_scale = Eigen::VectorXd::Zero(jacobian_.rows());
    for (int k = 0; k < jacobian_.outerSize(); ++k) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian_, k); it; ++it) {
        row_scale[it.row()] = std::max(row_scale[it.row()], std::abs(it.value()));
      }
    }
    if ((row_scale.array() > 0.0).all()) {
      // Newton's last iterations need only the reduction that lands below its tolerance; the
      // margin of 1000 covers GMRES' 2-norm against Newton's largest-entry test.
      GmresSettings krylov = newton.krylov;
      krylov.relative_tolerance = std::max(krylov.relative_tolerance, std::min(1e-3, 1e-3 * newton.relative_tolerance / merit));
      const Eigen::VectorXd weight = row_scale.cwiseInverse();
      const GmresReport g = gmres(
          [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = weight.cwiseProduct(jacobian_ * in); },
          [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = solver_.solve_unrefined(in.cwiseProduct(row_scale)); },
          -weight.cwiseProduct(residual), correction, krylov);
      report.krylov_iterations += g.iterations;
      if (g.converged) {
        if (g.iterations > newton.refactorise_after) forget_factorisation();
        return true;
      }
    }
  }
  ++report.factorisations;
  if (!solver_.factorize(jacobian_)) {
    forget_factorisation();
    return false;
  }
  factorised_numbering_ = dofs_.numbering();
  correction = solver_.solve(-residual);
  return true;
}

ErosionStepReport ErosionModel::step(double dt_s, const ErosionNewtonSettings& newton) {
  if (!(dt_s >= 0.0)) throw std::invalid_argument("erosion step: dt = " + format_number(dt_s) + " s; accepted >= 0 s");
  using clock = std::chrono::steady_clock;
  const Eigen::VectorXd start = now_;
  ErosionStepReport report;
  auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  auto assemble_and_measure = [&]() {
    Eigen::VectorXd residual, magnitude;
    const auto t = clock::now();
    assemble(dt_s, residual, magnitude);
    report.assembly_s += seconds_since(t);
    report.residual = measure(residual, magnitude);
    return residual;
  };
  auto merit = [&]() { return *std::max_element(report.residual.begin(), report.residual.end()); };
  auto fail = [&](const std::string& why) {
    now_ = start;
    forget_factorisation();  // of a state the step left
    throw NewtonDivergence("erosion step at " + at_time(time_s_) + ", dt = " + std::to_string(dt_s) + " s: " + why);
  };
  Eigen::VectorXd residual = assemble_and_measure();
  for (;;) {
    if (merit() <= newton.relative_tolerance) break;
    if (report.iterations == newton.max_iterations) {
      std::ostringstream worst;
      worst << std::setprecision(3);
      for (int f = 0; f < erosion_fields; ++f) {
        worst << (f ? ", " : "") << erosion_field_name(f) << ' ' << report.residual[static_cast<std::size_t>(f)];
      }
      worst << "; accepted <= " << newton.relative_tolerance;
      fail("no convergence after " + std::to_string(report.iterations) + " Newton iterations (residual over scale: " +
           worst.str() + ")");
    }
    const auto t = clock::now();
    Eigen::VectorXd correction;
    if (!newton_correction(residual, merit(), newton, report, correction)) {
      fail("the Jacobian of " + std::to_string(jacobian_.rows()) + " equations is singular (Newton iteration " +
           std::to_string(report.iterations + 1) + ")");
    }
    report.solve_s += seconds_since(t);
    ++report.iterations;
    if (!correction.allFinite()) {
      fail("the correction of Newton iteration " + std::to_string(report.iterations) + " has " +
           std::to_string((!correction.array().isFinite()).count()) + " entries not finite");
    }
    // Backtracking: halve the step until the largest scaled residual falls.
    const Eigen::VectorXd base = now_;
    const double before = merit();
    double length = 1.0;
    for (int cut = 0;; ++cut) {
      for (int k = 0; k < dofs_.size(); ++k) {
        const int row = dofs_.equation(k);
        if (row >= 0) now_[k] = base[k] + length * correction[row];
      }
      try {
        residual = assemble_and_measure();
      } catch (const InvertedElement&) {  // a too long step: a shorter one may not
        report.residual.fill(HUGE_VAL);
      }
      if (merit() < before || cut == newton.line_search_halvings) break;
      length *= 0.5;
      ++report.line_search_cuts;
    }
    if (!std::isfinite(merit())) {
      fail("the residual of Newton iteration " + std::to_string(report.iterations) + " is not finite after " +
           std::to_string(newton.line_search_halvings) + " halvings of the line search");
    }
    if (newton.on_iteration) newton.on_iteration(report.iterations, merit());
  }
  try {
    check_state(newton);
  } catch (const ErosionStateError&) {
    now_ = start;
    forget_factorisation();
    throw;
  }
  discharged_m2_ += dt_s * discharge_rate_m2_s();
  update_skeleton();
  old_ = now_;
  time_s_ += dt_s;
  return report;
}

namespace {

CriticalStateParams checked(const CriticalStateParams& params, const char* what) {
  if (const ParameterCheck problem = check(params)) {
    char message[256];
    format_problem(*problem, message, sizeof message);
    throw std::invalid_argument(std::string("erosion model: ") + what + ": " + message);
  }
  return params;
}

}  // namespace

void ErosionModel::enable_suffusion_strains(const CriticalStateParams& params) {
  suffusion_params_ = checked(params, "suffusion strains");
}

void ErosionModel::enable_critical_state_skeleton(const CriticalStateParams& params) {
  skeleton_params_ = checked(params, "critical-state skeleton");
  update_tangents();
}

// The strains of erosion for the next step at a point whose fines content fell in this one:
// Eqs 6.41-6.43 at the point's p' and q (compression-positive invariants of its effective
// stress), the in-plane strain along the in-plane stress deviator (plane strain has no
// out-of-plane strain to give it). Zero, and beyond_strength set, where the stress ratio is at or
// beyond the peak strength of the new state.
Eigen::Vector3d ErosionModel::suffusion_strain_increment(const PointStressState& stress, PointHistory& h,
                                                         double void_ratio, double fines_content,
                                                         bool& beyond_strength) const {
  const Eigen::Vector3d& s = stress.in_plane_Pa;
  const double mean = -(s[0] + s[1] + stress.out_of_plane_Pa) / 3.0;
  if (!(mean > 0.0)) return Eigen::Vector3d::Zero();
  const double dxx = -s[0] - mean, dyy = -s[1] - mean, dzz = -stress.out_of_plane_Pa - mean;
  const double deviatoric = std::sqrt(1.5 * (dxx * dxx + dyy * dyy + dzz * dzz + 2.0 * s[2] * s[2]));
  const StrainIncrement d = constant_stress_strain_increment(
      *suffusion_params_, {h.void_ratio, h.fines_content, mean, deviatoric}, {void_ratio, fines_content, mean, deviatoric});
  if (!std::isfinite(d.volumetric) || !std::isfinite(d.shear)) {
    beyond_strength = true;
    return Eigen::Vector3d::Zero();
  }
  const double half_difference = 0.5 * (s[0] - s[1]);
  const double in_plane = std::sqrt(2.0 * half_difference * half_difference + 2.0 * s[2] * s[2]);
  Eigen::Vector3d increment(-0.5 * d.volumetric, -0.5 * d.volumetric, 0.0);
  if (in_plane > 0.0) {
    const double along = std::sqrt(1.5) * d.shear / in_plane;
    increment += along * Eigen::Vector3d(half_difference, -half_difference, 2.0 * s[2]);
  }
  h.shear_strain += std::abs(d.shear);
  return increment;
}

// After a converged step: each point's stress, p' and J carried to the step's end; the tangent
// at the new state (critical-state skeleton); the strains of erosion for the next step.
void ErosionModel::update_skeleton() {
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  long failed = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(+ : failed)
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const auto k = static_cast<std::size_t>(e);
    const NodeCoordinates x = element_coordinates(mesh_, e);
    const ErosionVector values = gather(now_, e), start = gather(old_, e);
    for (std::size_t g = 0; g < points.size(); ++g) {
      SkeletonPoint& point = skeleton_[k][g];
      const ErosionPointFields f = erosion_point_fields(x, material_, values, points[g].xi, point);
      const Eigen::Vector3d strain = erosion_point_strain_increment(x, values, start, static_cast<int>(g));
      const PointStressState stress = erosion_point_stress(strain, point);
      const PointStressState stress_start{point.effective_stress_Pa, point.out_of_plane_stress_Pa};
      point.effective_stress_Pa = stress.in_plane_Pa;
      point.out_of_plane_stress_Pa = stress.out_of_plane_Pa;
      point.mean_stress_Pa = -(stress.in_plane_Pa[0] + stress.in_plane_Pa[1] + stress.out_of_plane_Pa) / 3.0;
      point.volume_ratio = f.volume_ratio;
      point.suffusion_strain_increment.setZero();
      PointHistory& h = history_[k][g];
      const double void_ratio = f.porosity / (1.0 - f.porosity);
      bool beyond_strength = false;
      if (f.fines_content < h.fines_content) {  // erosion here in this step
        if (suffusion_params_) {
          point.suffusion_strain_increment =
              suffusion_strain_increment(stress, h, void_ratio, f.fines_content, beyond_strength);
        }
        h.void_ratio = void_ratio;
        h.fines_content = f.fines_content;
      }
      if (skeleton_params_) beyond_strength |= hold_to_peak_strength(point, void_ratio, f.fines_content);
      if (beyond_strength) ++failed;
      const PointStressState stress_change{point.effective_stress_Pa - stress_start.in_plane_Pa,
                                           point.out_of_plane_stress_Pa - stress_start.out_of_plane_Pa};
      h.plastic_shear_strain += plastic_shear_increment(strain, stress_change, point);
      if (skeleton_params_) set_tangent(point, f);
    }
  }
  failed_points_ += failed;
}

// A critical-state point's stress beyond its peak strength (the step's loading, or erosion
// lowering M_p) held to it: the excess deviator is shed, and the next step's equilibrium hands
// it to the neighbours (predictor within_peak_strength). true when the stress was beyond.
bool ErosionModel::hold_to_peak_strength(SkeletonPoint& point, double void_ratio, double fines_content) const {
  const Eigen::Matrix3d compression = compression_tensor(point.effective_stress_Pa, point.out_of_plane_stress_Pa);
  const Eigen::Matrix3d held = within_peak_strength(*skeleton_params_, compression, void_ratio, fines_content,
                                                    material_.minimum_mean_stress_Pa);
  if (held == compression) return false;
  point.effective_stress_Pa << -held(0, 0), -held(1, 1), -held(0, 1);
  point.out_of_plane_stress_Pa = -held(2, 2);
  return true;
}

void ErosionModel::set_tangent(SkeletonPoint& point, const ErosionPointFields& fields) const {
  point.tangent_Pa = critical_state_tangent(*skeleton_params_, point.effective_stress_Pa, point.out_of_plane_stress_Pa,
                                            fields.porosity / (1.0 - fields.porosity), fields.fines_content,
                                            material_.minimum_mean_stress_Pa);
  point.bulk_modulus_Pa = tangent_bulk_modulus(point.tangent_Pa);
  const StressInvariants stress =
      invariants(compression_tensor(point.effective_stress_Pa, point.out_of_plane_stress_Pa));
  const ElasticModuli moduli = elastic_moduli(
      *skeleton_params_, {fields.porosity / (1.0 - fields.porosity), fields.fines_content,
                          std::max(stress.mean_stress_Pa, material_.minimum_mean_stress_Pa), stress.deviatoric_stress_Pa});
  point.elastic_bulk_Pa = moduli.bulk_Pa;
  point.elastic_shear_Pa = moduli.shear_Pa;
}

void ErosionModel::update_tangents() {
  const std::vector<QuadraturePoint>& points = gauss_square(3);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const auto k = static_cast<std::size_t>(e);
    const NodeCoordinates x = element_coordinates(mesh_, e);
    const ErosionVector values = gather(now_, e);
    for (std::size_t g = 0; g < points.size(); ++g) {
      SkeletonPoint& point = skeleton_[k][g];
      set_tangent(point, erosion_point_fields(x, material_, values, points[g].xi, point));
    }
  }
}

double ErosionModel::suffusion_shear_strain(int element, int g) const {
  return history_[static_cast<std::size_t>(element)][static_cast<std::size_t>(g)].shear_strain;
}

double ErosionModel::plastic_shear_strain(int element, int g) const {
  return history_[static_cast<std::size_t>(element)][static_cast<std::size_t>(g)].plastic_shear_strain;
}

namespace {

std::span<double> values(double& x) { return {&x, 1}; }
std::span<const double> values(const double& x) { return {&x, 1}; }
template <class Derived>
std::span<double> values(Eigen::PlainObjectBase<Derived>& m) { return {m.data(), static_cast<std::size_t>(m.size())}; }
template <class Derived>
std::span<const double> values(const Eigen::PlainObjectBase<Derived>& m) {
  return {m.data(), static_cast<std::size_t>(m.size())};
}

// A Gauss point's restart values, each field once, in the order of point_history(): its
// SkeletonPoint and its history. Point and History const to save, non-const to restore.
template <class Point, class History>
auto point_values(Point& p, History& h) {
  return std::array{values(p.effective_stress_Pa), values(p.out_of_plane_stress_Pa),
                    values(p.suffusion_strain_increment), values(p.mean_stress_Pa),
                    values(p.volume_ratio), values(p.bulk_modulus_Pa),
                    values(p.tangent_Pa), values(p.elastic_bulk_Pa),
                    values(p.elastic_shear_Pa), values(h.void_ratio),
                    values(h.fines_content), values(h.shear_strain),
                    values(h.plastic_shear_strain)};
}

template <class History>
std::size_t values_per_point() {
  SkeletonPoint p;
  History h{};
  std::size_t count = 0;
  for (const auto field : point_values(p, h)) count += field.size();
  return count;
}

}  // namespace

std::vector<double> ErosionModel::point_history() const {
  std::vector<double> out;
  out.reserve(history_.size() * 9 * values_per_point<PointHistory>());
  for (std::size_t e = 0; e < history_.size(); ++e) {
    for (std::size_t g = 0; g < 9; ++g) {
      for (const auto field : point_values(skeleton_[e][g], history_[e][g])) out.insert(out.end(), field.begin(), field.end());
    }
  }
  return out;
}

void ErosionModel::restore_point_history(const std::vector<double>& history, long failed_points) {
  const std::size_t per_point = values_per_point<PointHistory>();
  if (history.size() != history_.size() * 9 * per_point) {
    throw std::invalid_argument("erosion model: restored point history has " + std::to_string(history.size()) +
                                " values, the mesh needs " + std::to_string(history_.size() * 9 * per_point) +
                                " (" + std::to_string(per_point) +
                                " per Gauss point; a checkpoint of another mesh or of an older version)");
  }
  const double* v = history.data();
  for (std::size_t e = 0; e < history_.size(); ++e) {
    for (std::size_t g = 0; g < 9; ++g) {
      for (const auto field : point_values(skeleton_[e][g], history_[e][g])) {
        std::copy_n(v, field.size(), field.begin());
        v += field.size();
      }
    }
  }
  failed_points_ = failed_points;
}

void ErosionModel::restore(double time_s, const Eigen::VectorXd& unknowns, double discharged_m2) {
  if (unknowns.size() != dofs_.size()) {
    throw std::invalid_argument("erosion model: restored state has " + std::to_string(unknowns.size()) +
                                " unknowns, the mesh has " + std::to_string(dofs_.size()));
  }
  now_ = old_ = unknowns;
  time_s_ = time_s;
  discharged_m2_ = discharged_m2;
  forget_factorisation();
}

ErosionPointFields ErosionModel::point_fields(int element, const Eigen::Vector2d& xi) const {
  // The skeleton state of the element's nearest Gauss point stands for the point's.
  const auto nearest = static_cast<std::size_t>(nearest_gauss_point(3, xi));
  return erosion_point_fields(element_coordinates(mesh_, element), material_, gather(now_, element), xi,
                              skeleton_[static_cast<std::size_t>(element)][nearest]);
}

PointStressState ErosionModel::effective_stress(int element, int g) const {
  const SkeletonPoint& p = skeleton_[static_cast<std::size_t>(element)][static_cast<std::size_t>(g)];
  return {p.effective_stress_Pa, p.out_of_plane_stress_Pa};
}

double ErosionModel::shear_strain(int element, const Eigen::Vector2d& xi, const Eigen::VectorXd& reference) const {
  const PointGeometry g = point_geometry(element_coordinates(mesh_, element), xi);
  return equivalent_shear_strain(
      strain_matrix(g.displacement_gradients) * (gather(now_, element) - gather(reference, element)).head<16>(), 0.0);
}

double ErosionModel::discharge_rate_m2_s() const {
  double rate = 0.0;
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const unsigned sides = outflow_sides_[static_cast<std::size_t>(e)];
    if (sides) rate += element_fines(element_coordinates(mesh_, e), material_, gather(now_, e), sides).discharge_m2_s;
  }
  return rate;
}

FinesBudget ErosionModel::fines() const {
  FinesBudget b;
  b.initial_m2 = initial_fines_m2_;
  b.discharged_m2 = discharged_m2_;
  for (int e = 0; e < static_cast<int>(mesh_.element_count()); ++e) {
    const ElementFines f = element_fines(element_coordinates(mesh_, e), material_, gather(now_, e), 0u);
    b.attached_m2 += f.attached_m2;
    b.fluidised_m2 += f.fluidised_m2;
  }
  return b;
}

double advance(ErosionModel& model, double end_time_s, double dt_s, const AdaptiveStepSettings& steps,
               const ErosionNewtonSettings& newton,
               const std::function<void(const ErosionStepReport&, double dt_taken_s, double dt_next_s)>& on_step,
               const std::function<void(double step_end_s)>& before_step) {
  if (!(steps.min_dt_s > 0.0 && steps.min_dt_s <= steps.max_dt_s && steps.cut > 0.0 && steps.cut < 1.0 &&
        steps.growth >= 1.0)) {
    throw std::invalid_argument("adaptive steps: min_dt " + format_number(steps.min_dt_s) + " s, max_dt " +
                                format_number(steps.max_dt_s) + " s, cut " + format_number(steps.cut) + ", growth " +
                                format_number(steps.growth) + "; accepted 0 < min_dt <= max_dt, 0 < cut < 1, growth >= 1");
  }
  dt_s = std::clamp(dt_s, steps.min_dt_s, steps.max_dt_s);
  while (model.time_s() < end_time_s) {
    const double remaining = end_time_s - model.time_s();
    const bool last = dt_s >= remaining * (1.0 - 1e-12);
    const double dt = last ? remaining : dt_s;
    // A failure that a shorter step may not meet cuts the step; any other error ends the run.
    auto cut_back = [&](const std::runtime_error& failure) {
      if (dt <= steps.min_dt_s) {
        throw StepFailure(std::string(failure.what()) + "; the time step cannot be cut below " +
                          std::to_string(steps.min_dt_s) + " s");
      }
      dt_s = std::max(dt * steps.cut, steps.min_dt_s);
    };
    try {
      if (before_step) before_step(model.time_s() + dt);
      const ErosionStepReport report = model.step(dt, newton);
      if (report.iterations <= steps.easy_iterations && !last) dt_s = std::min(dt_s * steps.growth, steps.max_dt_s);
      if (on_step) on_step(report, dt, dt_s);
    } catch (const NewtonDivergence& failure) {
      cut_back(failure);
    } catch (const ErosionStateError& failure) {
      cut_back(failure);
    } catch (const InvertedElement& failure) {
      cut_back(failure);
    }
  }
  return dt_s;
}

}  // namespace suffusion::fem
