#include "suffusion/training/critical_state_fit.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstring>
#include <stdexcept>

#include "suffusion/predictor/drained_triaxial.hpp"
#include "suffusion/predictor/parameter_tables.hpp"
#include "suffusion/training/run_cases.hpp"

namespace suffusion::training {

namespace {

constexpr double volumetric_weight = 10.0;  // 1 % of eps_v weighs as 0.1 of q / p'_0
constexpr int driver_steps = 400;  // RK2 increments of the driver (200 diverge from some starts)

constexpr CriticalStateParameter all[] = {CriticalStateParameter::phi_c, CriticalStateParameter::e_hc_cr0,
                                          CriticalStateParameter::lambda, CriticalStateParameter::G_0,
                                          CriticalStateParameter::n_p, CriticalStateParameter::n_d,
                                          CriticalStateParameter::A_d};

// The parameter-file key of each CriticalStateParameter, in the enum's order (the fit's
// variables); units and bounds come from the model's table, the bounds in the file's units.
constexpr const char* keys[] = {"critical_state.phi_c", "critical_state.e_hc_cr0", "critical_state.lambda",
                                "critical_state.G_0",   "critical_state.n_p",      "critical_state.n_d",
                                "critical_state.A_d"};

const CriticalStateParameterEntry& entry(CriticalStateParameter which) {
  return *find_parameter(critical_state_parameters, keys[static_cast<int>(which)]);
}
double& field(CriticalStateParams& p, CriticalStateParameter which) { return p.*entry(which).member; }
double file_unit(CriticalStateParameter which) { return entry(which).to_si; }
const FitBounds& bounds(CriticalStateParameter which) { return entry(which).fit; }

void check_cases(const std::vector<TriaxialCase>& cases) {
  if (cases.empty()) throw std::invalid_argument("critical-state fit: no cases");
  for (const TriaxialCase& c : cases) {
    const std::size_t n = c.axial_strain.size();
    if (n < 5 || c.deviatoric_stress_Pa.size() != n || c.volumetric_strain.size() != n) {
      throw std::invalid_argument("critical-state fit: case '" + c.name + "' needs at least 5 points of eps_a, q and eps_v");
    }
    for (std::size_t k = 1; k < n; ++k) {
      if (!(c.axial_strain[k] > c.axial_strain[k - 1]) || !std::isfinite(c.deviatoric_stress_Pa[k]) ||
          !std::isfinite(c.volumetric_strain[k])) {
        throw std::invalid_argument("critical-state fit: case '" + c.name + "' point " + std::to_string(k) +
                                    ": strains must increase and values be finite");
      }
    }
    if (const ParameterCheck problem = check(c.initial)) {
      char message[200];
      format_problem(*problem, message, sizeof message);
      throw std::invalid_argument("critical-state fit: case '" + c.name + "' initial state: " + message);
    }
  }
}

}  // namespace

const char* parameter_name(CriticalStateParameter p) { return std::strchr(entry(p).key, '.') + 1; }

const char* parameter_unit(CriticalStateParameter p) { return entry(p).unit; }

double parameter_value(const CriticalStateParams& params, CriticalStateParameter p) {
  return field(const_cast<CriticalStateParams&>(params), p) / file_unit(p);  // reads only
}

TriaxialPrediction predict_triaxial(const CriticalStateParams& params, const TriaxialCase& c) {
  const std::vector<TriaxialPoint> path = drained_triaxial(params, c.initial, c.axial_strain.back(), driver_steps);
  TriaxialPrediction out;
  const double h = c.axial_strain.back() / driver_steps;
  for (const double strain : c.axial_strain) {
    const double position = std::clamp(strain / h, 0.0, static_cast<double>(driver_steps));
    const auto k = std::min(static_cast<std::size_t>(position), static_cast<std::size_t>(driver_steps - 1));
    const double w = position - static_cast<double>(k);
    out.deviatoric_stress_Pa.push_back((1 - w) * path[k].deviatoric_stress_Pa + w * path[k + 1].deviatoric_stress_Pa);
    out.volumetric_strain.push_back((1 - w) * path[k].volumetric_strain + w * path[k + 1].volumetric_strain);
  }
  return out;
}

CriticalStateFit fit_critical_state(const std::vector<TriaxialCase>& cases, const CriticalStateParams& start,
                                    const LeastSquaresSettings& settings) {
  check_cases(cases);
  const std::size_t n = std::size(all);
  const double bulk_to_shear = start.bulk_modulus_ref_Pa / start.shear_modulus_ref_Pa;
  LeastSquaresProblem problem;
  std::vector<double> x0;
  for (const CriticalStateParameter p : all) {
    const FitBounds& b = bounds(p);
    problem.lower.push_back(b.lower);
    problem.upper.push_back(b.upper);
    x0.push_back(std::clamp(parameter_value(start, p), b.lower, b.upper));
  }
  for (const TriaxialCase& c : cases) problem.residual_count += 2 * c.axial_strain.size();
  const auto params_at = [&](const std::vector<double>& x) {
    CriticalStateParams p = start;
    for (std::size_t i = 0; i < n; ++i) field(p, all[i]) = x[i] * file_unit(all[i]);
    p.bulk_modulus_ref_Pa = bulk_to_shear * p.shear_modulus_ref_Pa;
    return p;
  };
  const auto residuals = [&](const std::vector<double>& x, std::vector<double>& r) {
    const CriticalStateParams p = params_at(x);
    std::size_t row = 0;
    for (const TriaxialCase& c : cases) {
      const TriaxialPrediction m = predict_triaxial(p, c);
      for (std::size_t k = 0; k < c.axial_strain.size(); ++k) {
        r[row++] = (m.deviatoric_stress_Pa[k] - c.deviatoric_stress_Pa[k]) / c.initial.mean_stress_Pa;
        r[row++] = volumetric_weight * (m.volumetric_strain[k] - c.volumetric_strain[k]);
      }
    }
  };
  problem.evaluate = [&](const std::vector<double>& x, std::vector<double>& r, std::vector<double>* jacobian) {
    residuals(x, r);
    if (jacobian == nullptr) return;
    std::vector<double> up(r.size()), down(r.size());
    for (std::size_t i = 0; i < n; ++i) {
      const double step = 1e-6 * (problem.upper[i] - problem.lower[i]);
      std::vector<double> xu = x, xd = x;
      xu[i] = std::min(x[i] + step, problem.upper[i]);
      xd[i] = std::max(x[i] - step, problem.lower[i]);
      residuals(xu, up);
      residuals(xd, down);
      for (std::size_t j = 0; j < r.size(); ++j) (*jacobian)[j * n + i] = (up[j] - down[j]) / (xu[i] - xd[i]);
    }
  };
  const LeastSquaresResult solution = solve_least_squares(problem, x0, settings);
  CriticalStateFit fit;
  fit.params = params_at(solution.x);
  fit.converged = solution.converged;
  for (std::size_t i = 0; i < n; ++i) {
    fit.fitted.push_back({all[i], solution.x[i], solution.standard_error[i], problem.lower[i], problem.upper[i],
                          solution.at_bound[i]});
  }
  std::vector<double> r(problem.residual_count);
  residuals(solution.x, r);
  double q_sum = 0.0, v_sum = 0.0;
  for (std::size_t j = 0; j < r.size(); j += 2) {
    q_sum += r[j] * r[j];
    v_sum += r[j + 1] * r[j + 1] / (volumetric_weight * volumetric_weight);
  }
  const double points = static_cast<double>(r.size() / 2);
  fit.rms_stress_ratio = std::sqrt(q_sum / points);
  fit.rms_volumetric_strain = std::sqrt(v_sum / points);
  return fit;
}

TriaxialCase triaxial_case_from_run(const std::filesystem::path& file) {
  const std::unique_ptr<RunReader> run = open_dem_run(file, "the critical-state fit needs dem_ref drained triaxial runs");
  const std::vector<double> axial = run->series("axial_strain").values,
                            volumetric = run->series("volumetric_strain").values, e = run->series("void_ratio").values,
                            p = run->series("mean_stress").values, q = run->series("deviatoric_stress").values;
  TriaxialCase c;
  c.name = run->text_attribute("scene");
  c.initial.fines_content = summary_value(*run, "prepared_fines_content");
  for (std::size_t r = 0; r < axial.size(); ++r) {
    if (std::isnan(axial[r])) continue;  // the axial strain is NaN outside the triaxial test
    if (c.axial_strain.empty()) {
      c.initial.void_ratio = e[r];
      c.initial.mean_stress_Pa = p[r];
    }
    if (!c.axial_strain.empty() && !(axial[r] > c.axial_strain.back())) continue;
    c.axial_strain.push_back(axial[r]);
    c.deviatoric_stress_Pa.push_back(q[r]);
    c.volumetric_strain.push_back(volumetric[r]);
  }
  if (c.axial_strain.size() < 5) {
    throw std::invalid_argument("train: " + file.string() + " holds no drained triaxial test (fewer than 5 rows)");
  }
  if (!std::isfinite(c.initial.fines_content)) {
    throw std::invalid_argument("train: " + file.string() + " has no prepared_fines_content in its summary");
  }
  return c;
}

}  // namespace suffusion::training
