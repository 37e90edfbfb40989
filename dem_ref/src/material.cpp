#include "suffusion/dem/material.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace suffusion::dem {

namespace {
using std::numbers::pi;
}  // namespace

MaterialPair material_pair(const Material& a, const Material& b) {
  const auto modulus_term = [](const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus_Pa;
  };
  const auto shear_term = [](const Material& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.young_modulus_Pa;
  };
  const double e = std::min(a.restitution, b.restitution);
  const double log_e = std::log(e);
  const double modulus = 1.0 / (modulus_term(a) + modulus_term(b));
  const double shear = 1.0 / (shear_term(a) + shear_term(b));
  return {modulus, shear, std::min(a.friction, b.friction), std::min(a.rolling_friction, b.rolling_friction),
          e >= 1.0 ? 0.0 : log_e / std::sqrt(log_e * log_e + pi * pi), std::sqrt(4.0 * shear / modulus)};
}

double hertz_contact_duration_s(const PairConstants& p, double v) {
  const double m = p.effective_mass_kg;
  const double e = p.effective_modulus_Pa;
  return 2.87 * std::pow(m * m / (p.effective_radius_m * e * e * v), 0.2);
}

double hertz_peak_overlap_m(const PairConstants& p, double v) {
  return std::pow(15.0 * p.effective_mass_kg * v * v /
                      (16.0 * p.effective_modulus_Pa * std::sqrt(p.effective_radius_m)),
                  0.4);
}

double rayleigh_time_step_s(const Material& m, double radius, double density) {
  const double shear_modulus = m.young_modulus_Pa / (2.0 * (1.0 + m.poisson_ratio));
  return pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace suffusion::dem
