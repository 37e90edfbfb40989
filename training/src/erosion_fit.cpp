#include "suffusion/training/erosion_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion::training {

namespace {

// The parameter-file key of each ErosionParameter, in the enum's order (the order of the fit's
// variables); units, bounds and log scaling come from the law's table.
constexpr const char* keys[] = {"erosion.m_0", "erosion.L_1",      "erosion.L_2", "erosion.c_e", "erosion.onset_steepness",
                                "erosion.v_fc", "erosion.lambda_e", "erosion.a_e", "erosion.b_e"};

const ErosionParameterEntry& entry(ErosionParameter which) {
  return *find_parameter(erosion_parameters, keys[static_cast<int>(which)]);
}

double& field(ThesisErosionParams& p, ErosionParameter which) { return p.*entry(which).member; }

// The fit's search bounds, in SI (the written unit of every erosion parameter).
const FitBounds& range(ErosionParameter which) { return entry(which).fit; }

bool sets_final_loss(ErosionParameter which) { return std::strcmp(entry(which).equation, "thesis Eq 6.2") == 0; }

std::vector<ErosionParameter> parameters_of(ErosionFitTarget target) {
  using P = ErosionParameter;
  switch (target) {
    case ErosionFitTarget::final_losses: return {P::m0, P::L1, P::L2, P::c_e, P::s, P::v_fc};
    case ErosionFitTarget::time_curves: return {P::lambda_e, P::a_e, P::b_e};
    case ErosionFitTarget::joint: return {P::m0, P::L1, P::L2, P::c_e, P::s, P::v_fc, P::lambda_e, P::a_e, P::b_e};
  }
  throw std::logic_error("erosion fit: unknown target");
}

void check_cases(const std::vector<ErosionCase>& cases) {
  if (cases.empty()) throw std::invalid_argument("erosion fit: no cases");
  for (const ErosionCase& c : cases) {
    if (c.time_s.empty() || c.time_s.size() != c.mass_loss.size()) {
      throw std::invalid_argument("erosion fit: case '" + c.name + "' has no points, or times and losses of different counts");
    }
    for (std::size_t k = 0; k < c.time_s.size(); ++k) {
      if (!std::isfinite(c.time_s[k]) || !std::isfinite(c.mass_loss[k]) || c.time_s[k] < 0.0) {
        throw std::invalid_argument("erosion fit: case '" + c.name + "' point " + std::to_string(k) +
                                    " is not a finite time >= 0 with a finite loss");
      }
    }
    if (!(c.conditions.seepage_velocity_m_s > 0.0)) {
      throw std::invalid_argument("erosion fit: case '" + c.name + "' has no seepage (v_f <= 0): nothing erodes it");
    }
    if (const ParameterCheck problem = check(c.conditions)) {
      char message[200];
      format_problem(*problem, message, sizeof message);
      throw std::invalid_argument("erosion fit: case '" + c.name + "': " + message);
    }
  }
}

}  // namespace

double parameter_value(const ThesisErosionParams& params, ErosionParameter which) {
  return field(const_cast<ThesisErosionParams&>(params), which);  // reads only
}

const char* parameter_name(ErosionParameter p) { return std::strchr(entry(p).key, '.') + 1; }

const char* parameter_unit(ErosionParameter p) { return entry(p).si_unit; }

std::vector<double> predicted_mass_loss(const ThesisErosionParams& params, const ErosionCase& c) {
  std::vector<double> m;
  for (const double t : c.time_s) m.push_back(advance_mass_loss(params, c.conditions, 0.0, t));
  return m;
}

ErosionFit fit_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitTarget target,
                           const ThesisErosionParams& start, const LeastSquaresSettings& settings) {
  check_cases(cases);
  const std::vector<ErosionParameter> fitted = parameters_of(target);
  const std::size_t n = fitted.size();
  LeastSquaresProblem problem;
  std::vector<double> x0;
  for (const ErosionParameter p : fitted) {
    const FitBounds& r = range(p);
    const double value = parameter_value(start, p);
    if (!(value >= r.lower && value <= r.upper)) {
      throw std::invalid_argument(std::string("erosion fit: the start of ") + parameter_name(p) + " = " +
                                  std::to_string(value) + " lies outside its bounds [" + std::to_string(r.lower) + ", " +
                                  std::to_string(r.upper) + "] " + parameter_unit(p));
    }
    problem.lower.push_back(r.logarithmic ? std::log(r.lower) : r.lower);
    problem.upper.push_back(r.logarithmic ? std::log(r.upper) : r.upper);
    x0.push_back(r.logarithmic ? std::log(value) : value);
  }
  const bool finals = target == ErosionFitTarget::final_losses;
  for (const ErosionCase& c : cases) problem.residual_count += finals ? 1 : c.time_s.size();

  const auto params_at = [&](const std::vector<double>& x) {
    ThesisErosionParams p = start;
    for (std::size_t i = 0; i < n; ++i) {
      const FitBounds& r = range(fitted[i]);
      // exp(log(bound)) can round past the bound; a value on it must stay a valid start
      field(p, fitted[i]) = r.logarithmic ? std::clamp(std::exp(x[i]), r.lower, r.upper) : x[i];
    }
    return p;
  };
  problem.evaluate = [&, params_at](const std::vector<double>& x, std::vector<double>& r, std::vector<double>* jacobian) {
    const ThesisErosionParams p = params_at(x);
    std::size_t row = 0;
    for (const ErosionCase& c : cases) {
      const double k = rate_constant(p, c.conditions);
      // d(rate)/d(theta) at m_e = 0: k dm_inf/dtheta for Eq 6.2's parameters, m_inf dk/dtheta for Eq 6.1's.
      const ThesisErosionRateDerivatives d = jacobian != nullptr ? mass_loss_rate_derivatives(p, c.conditions, 0.0)
                                                                 : ThesisErosionRateDerivatives{};
      const auto emit = [&](double t, double observed, bool final_loss) {
        r[row] = (final_loss ? final_mass_loss(p, c.conditions) : advance_mass_loss(p, c.conditions, 0.0, t)) - observed;
        if (jacobian != nullptr) {
          const double decay = std::exp(-k * t);
          for (std::size_t i = 0; i < n; ++i) {
            const double rate_derivative = parameter_value(d.parameters, fitted[i]);
            double dm;
            if (final_loss) {
              dm = sets_final_loss(fitted[i]) ? rate_derivative / k : 0.0;
            } else {
              dm = sets_final_loss(fitted[i]) ? rate_derivative * (1.0 - decay) / k : rate_derivative * t * decay;
            }
            (*jacobian)[row * n + i] = range(fitted[i]).logarithmic ? dm * parameter_value(p, fitted[i]) : dm;
          }
        }
        ++row;
      };
      if (finals) {
        emit(c.time_s.back(), c.mass_loss.back(), true);
      } else {
        for (std::size_t q = 0; q < c.time_s.size(); ++q) emit(c.time_s[q], c.mass_loss[q], false);
      }
    }
  };
  const LeastSquaresResult solution = solve_least_squares(problem, x0, settings);

  ErosionFit fit;
  fit.params = params_at(solution.x);
  fit.residuals = problem.residual_count;
  fit.evaluations = solution.evaluations;
  fit.converged = solution.converged;
  fit.rms_residual = std::sqrt(solution.sum_of_squares / static_cast<double>(problem.residual_count));
  for (std::size_t i = 0; i < n; ++i) {
    const FitBounds& r = range(fitted[i]);
    const double value = parameter_value(fit.params, fitted[i]);
    fit.fitted.push_back({fitted[i], value, r.logarithmic ? value * solution.standard_error[i] : solution.standard_error[i],
                          r.lower, r.upper, solution.at_bound[i]});
  }
  return fit;
}

}  // namespace suffusion::training
