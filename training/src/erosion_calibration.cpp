#include "suffusion/training/erosion_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace suffusion::training {

namespace {

// The cases grouped by scene, in the order the scenes first appear.
std::vector<std::vector<ErosionCase>> by_scene(const std::vector<ErosionCase>& cases) {
  std::vector<std::vector<ErosionCase>> groups;
  std::map<std::string, std::size_t> index;
  for (const ErosionCase& c : cases) {
    const auto [it, added] = index.emplace(c.name, groups.size());
    if (added) groups.emplace_back();
    groups[it->second].push_back(c);
  }
  return groups;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const double position = fraction * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

}  // namespace

ErosionCalibration calibrate_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                         const ThesisErosionParams& start, const LeastSquaresSettings& settings) {
  ErosionCalibration calibration;
  if (method == ErosionFitMethod::staged) {
    const ErosionFit finals = fit_erosion_law(cases, ErosionFitTarget::final_losses, start, settings);
    const ErosionFit curves = fit_erosion_law(cases, ErosionFitTarget::time_curves, finals.params, settings);
    calibration.params = curves.params;
    calibration.fitted = finals.fitted;
    calibration.fitted.insert(calibration.fitted.end(), curves.fitted.begin(), curves.fitted.end());
    calibration.rms_residual = curves.rms_residual;
    calibration.converged = finals.converged && curves.converged;
  } else {
    const ErosionFit joint = fit_erosion_law(cases, ErosionFitTarget::joint, start, settings);
    calibration.params = joint.params;
    calibration.fitted = joint.fitted;
    calibration.rms_residual = joint.rms_residual;
    calibration.converged = joint.converged;
  }
  return calibration;
}

CaseError pooled_error(const ThesisErosionParams& params, const std::vector<ErosionCase>& cases) {
  double sum_sq = 0.0, sum = 0.0, sum_obs_sq = 0.0;
  std::size_t count = 0;
  for (const ErosionCase& c : cases) {
    const std::vector<double> m = predicted_mass_loss(params, c);
    for (std::size_t k = 0; k < m.size(); ++k) {
      sum_sq += (m[k] - c.mass_loss[k]) * (m[k] - c.mass_loss[k]);
      sum += c.mass_loss[k];
      sum_obs_sq += c.mass_loss[k] * c.mass_loss[k];
      ++count;
    }
  }
  if (count == 0) return {NAN, NAN};
  const double n = static_cast<double>(count);
  const double total = sum_obs_sq - sum * sum / n;
  return {std::sqrt(sum_sq / n), total > 0.0 ? 1.0 - sum_sq / total : NAN};
}

CaseError case_error(const ThesisErosionParams& params, const ErosionCase& c) { return pooled_error(params, {c}); }

Bootstrap bootstrap_erosion_law(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                const ErosionCalibration& full, int resamples, unsigned seed,
                                const LeastSquaresSettings& settings, const CalibrationProgress& progress) {
  const std::vector<std::vector<ErosionCase>> scenes = by_scene(cases);
  if (scenes.size() < 2) throw std::invalid_argument("bootstrap: needs at least 2 scenes, got " + std::to_string(scenes.size()));
  if (resamples < 20) throw std::invalid_argument("bootstrap: needs at least 20 resamples, got " + std::to_string(resamples));
  LeastSquaresSettings local = settings;
  local.global_evaluations = 0;  // from the full optimum: the resample's optimum lies near it
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::size_t> pick(0, scenes.size() - 1);
  std::vector<std::vector<double>> values(full.fitted.size());
  Bootstrap result;
  for (int b = 0; b < resamples; ++b) {
    std::vector<ErosionCase> resample;
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const std::vector<ErosionCase>& scene = scenes[pick(random)];
      resample.insert(resample.end(), scene.begin(), scene.end());
    }
    try {
      const ErosionCalibration fit = calibrate_erosion_law(resample, method, full.params, local);
      for (std::size_t i = 0; i < fit.fitted.size(); ++i) values[i].push_back(fit.fitted[i].value);
      ++result.resamples;
    } catch (const std::exception& error) {
      ++result.failed;  // e.g. fewer distinct final losses than Eq 6.2 has parameters
      if (result.first_failure.empty()) result.first_failure = error.what();
    }
    if (progress) progress(static_cast<std::size_t>(b + 1), static_cast<std::size_t>(resamples));
  }
  for (std::size_t i = 0; i < full.fitted.size(); ++i) {
    const bool any = !values[i].empty();
    result.intervals.push_back({full.fitted[i].parameter, any ? percentile(values[i], 0.025) : NAN,
                                any ? percentile(values[i], 0.975) : NAN});
  }
  return result;
}

std::vector<HeldOutScene> leave_one_scene_out(const std::vector<ErosionCase>& cases, ErosionFitMethod method,
                                              const ThesisErosionParams& start, const LeastSquaresSettings& settings,
                                              const CalibrationProgress& progress) {
  const std::vector<std::vector<ErosionCase>> scenes = by_scene(cases);
  if (scenes.size() < 3) {
    throw std::invalid_argument("cross-validation: needs at least 3 scenes, got " + std::to_string(scenes.size()));
  }
  std::vector<HeldOutScene> result;
  for (std::size_t out = 0; out < scenes.size(); ++out) {
    std::vector<ErosionCase> rest;
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      if (k != out) rest.insert(rest.end(), scenes[k].begin(), scenes[k].end());
    }
    const ErosionCalibration fit = calibrate_erosion_law(rest, method, start, settings);
    result.push_back({scenes[out].front().name, pooled_error(fit.params, scenes[out])});
    if (progress) progress(out + 1, scenes.size());
  }
  return result;
}

}  // namespace suffusion::training
