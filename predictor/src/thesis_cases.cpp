#include "suffusion/predictor/thesis_cases.hpp"

namespace suffusion {

ElementParams thesis_case_params(const ThesisCase& c) {
  ElementParams p;
  p.erosion = thesis_table_6_3_cfd_dem();
  p.soil = thesis_table_6_4_critical_state();
  p.soil.size_ratio = 6.0;
  p.permeability = {PermeabilityLaw::fines_content, 2.1e-3, 4.0, 3.0, 2.0};
  p.initial_fines_content = 0.35;
  p.initial_void_ratio = c.void_ratio;
  p.deviatoric_stress_Pa = c.stress_ratio * c.mean_stress_Pa;
  p.confining_stress_Pa = c.mean_stress_Pa - p.deviatoric_stress_Pa / 3.0;
  return p;
}

ElementParams thesis_laboratory_params(double deviatoric_stress_Pa) {
  ElementParams p;
  p.erosion = thesis_table_6_4_laboratory();
  p.soil = thesis_table_6_4_critical_state();
  p.initial_fines_content = 0.35;
  p.initial_void_ratio = 0.53;
  p.permeability = {PermeabilityLaw::fines_content, 0.0, 4.0, 3.0, 2.0};
  const double porosity0 = p.initial_void_ratio / (1.0 + p.initial_void_ratio);
  p.permeability.initial_m_s = 7.5e-5 * printed_law_factor(p.permeability, porosity0, p.initial_fines_content);
  p.confining_stress_Pa = thesis_laboratory_confining_Pa;
  p.deviatoric_stress_Pa = deviatoric_stress_Pa;
  return p;
}

}  // namespace suffusion
