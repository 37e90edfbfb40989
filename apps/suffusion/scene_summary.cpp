#include "scene_summary.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "suffusion/common/format.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion::cli {

void print_summary(const ElementScene& scene, const std::string& file, std::ostream& out) {
  using units::kilopascal;
  using units::minute;
  out << "scene        " << scene.name << "  (element, " << file << ")\n";
  if (!scene.description.empty()) out << "             " << scene.description << '\n';
  out << "sample       f_c0 = " << format_number(scene.element.initial_fines_content)
      << ", e_0 = " << format_number(scene.element.initial_void_ratio)
      << ", rho_s = " << format_number(scene.solid_density_kg_m3) << " kg/m^3\n";
  out << "stress       sigma'_r = " << format_number(scene.element.confining_stress_Pa / kilopascal)
      << " kPa, q = " << format_number(scene.element.deviatoric_stress_Pa / kilopascal)
      << " kPa, p' = " << format_fixed(scene.mean_stress_Pa() / kilopascal, 2)
      << " kPa, eta = q/p' = " << format_fixed(scene.stress_ratio(), 3) << '\n';
  out << "permeability ";
  const PermeabilityParams& law = scene.element.permeability;
  if (law.law == PermeabilityLaw::fines_content) {
    out << "Eq 6.16, initial k = " << format_number(law.initial_m_s)
        << " m/s, m_k = " << format_number(law.pore_geometry_index) << '\n';
  } else {
    out << "Eq 7.10, initial k = " << format_number(law.initial_m_s)
        << " m/s, k1 = " << format_number(law.porosity_exponent)
        << ", k2 = " << format_number(law.solid_fraction_exponent) << '\n';
  }
  // Each level with the time it is reached, a few per line.
  std::vector<std::string> levels;
  double last_level = 0.0;
  for (const GradientBreakpoint& p : scene.gradient.breakpoints()) {
    if (p.time_s > scene.end_time_s) break;
    if (p.gradient == last_level) continue;
    last_level = p.gradient;
    levels.push_back(format_number(p.time_s / minute) + " min: " + format_fixed(p.gradient, 2));
  }
  out << "gradient     " << levels.size() << " levels (reached at):";
  for (std::size_t k = 0; k < levels.size(); ++k) {
    out << (k % 6 == 0 ? "\n               " : ",  ") << levels[k];
  }
  out << '\n';
  const auto rows = static_cast<long long>(std::floor(scene.end_time_s / scene.output_interval_s)) + 1;
  out << "output       " << format_number(scene.end_time_s / minute) << " min, every "
      << format_number(scene.output_interval_s / minute) << " min (" << rows << " rows) -> "
      << scene.run_file << '\n';
}

}  // namespace suffusion::cli
