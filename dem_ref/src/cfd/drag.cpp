#include "suffusion/cfd/drag.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace suffusion::cfd {

namespace {

using std::numbers::pi;

double ergun(double alpha_f, double re) { return 200.0 * (1.0 - alpha_f) / alpha_f + 7.0 / 3.0 * re; }

double wen_yu(double alpha_f, double re) {
  const double a_re = alpha_f * re;
  const double viscous = 24.0 / alpha_f * (1.0 + 0.15 * std::pow(a_re, 0.687));
  return std::pow(alpha_f, -1.65) * std::max(viscous, 0.44 * re);
}

double di_felice(double alpha_f, double re) {
  const double a_re = alpha_f * re;
  const double chi = a_re > 0.0 ? 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(a_re), 2)) : 3.7;
  // (0.63 + 4.8 / sqrt(a Re))^2 Re = (0.63 sqrt(Re) + 4.8 / sqrt(a))^2
  const double root = 0.63 * std::sqrt(re) + 4.8 / std::sqrt(alpha_f);
  return root * root * std::pow(alpha_f, 2.0 - chi);
}

}  // namespace

const char* drag_law_name(DragLaw law) {
  switch (law) {
    case DragLaw::ergun: return "ergun";
    case DragLaw::wen_yu: return "wen_yu";
    case DragLaw::gidaspow_lu: return "gidaspow_lu";
    case DragLaw::di_felice: return "di_felice";
  }
  return "?";
}

double particle_reynolds(const Fluid& fluid, double diameter_m, double relative_speed_m_s) {
  return fluid.density_kg_m3 * relative_speed_m_s * diameter_m / fluid.viscosity_Pa_s;
}

double gidaspow_lu_weight(double fluid_fraction) {
  return std::atan(150.0 * 1.75 * (0.8 - fluid_fraction)) / pi + 0.5;
}

double drag_coefficient_times_reynolds(DragLaw law, double alpha_f, double re) {
  if (!(alpha_f > 0.0 && alpha_f <= 1.0) || !(re >= 0.0)) {
    throw std::invalid_argument("drag: fluid fraction " + std::to_string(alpha_f) + " outside (0, 1] or Re_p " +
                                std::to_string(re) + " < 0");
  }
  switch (law) {
    case DragLaw::ergun: return ergun(alpha_f, re);
    case DragLaw::wen_yu: return wen_yu(alpha_f, re);
    case DragLaw::gidaspow_lu: {
      const double psi = gidaspow_lu_weight(alpha_f);
      return psi * ergun(alpha_f, re) + (1.0 - psi) * wen_yu(alpha_f, re);
    }
    case DragLaw::di_felice: return di_felice(alpha_f, re);
  }
  return 0.0;
}

double drag_exchange_kg_s(DragLaw law, const Fluid& fluid, double alpha_f, double diameter_m,
                          double relative_speed_m_s) {
  const double re = particle_reynolds(fluid, diameter_m, relative_speed_m_s);
  return pi / 8.0 * fluid.viscosity_Pa_s * diameter_m * drag_coefficient_times_reynolds(law, alpha_f, re);
}

Eigen::Vector3d drag_force_N(DragLaw law, const Fluid& fluid, double alpha_f, double diameter_m,
                             const Eigen::Vector3d& relative_velocity_m_s) {
  return drag_exchange_kg_s(law, fluid, alpha_f, diameter_m, relative_velocity_m_s.norm()) * relative_velocity_m_s;
}

}  // namespace suffusion::cfd
