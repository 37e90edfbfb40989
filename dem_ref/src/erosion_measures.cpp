#include "suffusion/dem/erosion_measures.hpp"

#include <cmath>
#include <algorithm>
#include <cstddef>

namespace suffusion::dem {

double critical_time_s(const ErosionSeries& s) {
  const std::size_t n = s.time_s.size();
  std::size_t first_loss = n;
  for (std::size_t k = 0; k < n && first_loss == n; ++k) {
    if (s.mass_loss_ratio[k] > 0.0) first_loss = k;
  }
  if (first_loss == n || n == 0 || !(s.surface_velocity_m_s[n - 1] > 0.0)) return NAN;
  std::size_t positive_from = n - 1;
  while (positive_from > 0 && s.surface_velocity_m_s[positive_from - 1] > 0.0) --positive_from;
  return s.time_s[std::max(first_loss, positive_from)];
}

double critical_gradient(const ErosionSeries& s) {
  const double t = critical_time_s(s);
  if (std::isnan(t)) return NAN;
  for (std::size_t k = 0; k < s.time_s.size(); ++k) {
    if (s.time_s[k] == t) return s.gradient[k];
  }
  return NAN;
}

double erosion_constant_1_m(const ErosionSeries& s) {
  const double t_c = critical_time_s(s);
  const std::size_t n = s.time_s.size();
  if (std::isnan(t_c) || n < 3) return NAN;
  const double final_fines = s.fines_content[n - 1];
  double numerator = 0.0, denominator = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (s.time_s[k] < t_c) continue;
    const double rate = (s.eroded_fines_volume_per_volume[k + 1] - s.eroded_fines_volume_per_volume[k - 1]) /
                        (s.time_s[k + 1] - s.time_s[k - 1]);
    const double x = (1.0 - s.porosity[k]) * (s.fines_content[k] - final_fines) * std::fabs(s.superficial_velocity_m_s[k]);
    numerator += rate * x;
    denominator += x * x;
  }
  return denominator > 0.0 ? numerator / denominator : NAN;
}

}  // namespace suffusion::dem
