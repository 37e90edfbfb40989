// Dam model parameters for the tests and the benchmark: the thesis §7.4 dam's soil as fem_ref's
// scene defaults have it (phi_0 = 0.375, f_c0 = 0.4, Eq 7.10 with k_1 = 3, k_2 = 2, k_0 =
// 7.5e-5 m/s, lambda_e = 2.5e3, a_e = 2, b_e = 0.5, p_ref = 30 kPa, f_rhs = 0.2; the Table 7.1
// critical state), with plausible factors in place of trained ones: N cells from the seepage
// point outward (the gradient and p' rising and falling along the path, eta = 0.4), a crest
// and a toe point. Under the 4-m head the first cells reach f_rhs within the 350 days.
#pragma once

#include <algorithm>

#include "suffusion/dam.h"
#include "suffusion/predictor/dam_model.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

namespace dam_test {

inline suffusion::DamModelParams thesis_dam(int cell_count) {
  using namespace suffusion;
  DamModelParams p;
  p.soil.initial_porosity = 0.375;
  p.soil.initial_fines_content = 0.4;
  p.soil.permeability = {PermeabilityLaw::porosity, 7.5e-5, 0.9, 3.0, 2.0};
  p.soil.erosion = {2.5e3, 2.0, 0.5, 30e3, 0.2};
  p.soil.critical_state = thesis_table_7_1_critical_state();
  p.cell_count = cell_count;
  const double area_m2 = 20.0 / cell_count;
  for (int i = 0; i < cell_count; ++i) {
    const double x = static_cast<double>(i) / cell_count;  // 0 at the seepage point
    const double p_Pa = 20e3 + 40e3 * x;
    p.cells[i] = {0.04 * (1.0 - 0.8 * x), 0.6 / cell_count, p_Pa, 0.4 * p_Pa, area_m2};
  }
  p.point_count = 2;
  DamPointParams& crest = p.points[0];
  crest = {0.002, 0.0005, 0.3, {}, {}, {}, {}, 0};
  DamPointParams& toe = p.points[1];
  toe = {0.001, 0.0008, 0.6, {}, {}, {}, {}, cell_count - 1};
  for (int i = 0; i < cell_count; ++i) {
    const double share = 1.0 / cell_count;
    crest.settlement_per_volumetric_strain[i] = 2.0 * share * (2.0 - static_cast<double>(i) / cell_count);
    crest.settlement_per_shear_strain[i] = 0.5 * share;
    crest.displacement_per_volumetric_strain[i] = 0.5 * share;
    crest.displacement_per_shear_strain[i] = 1.0 * share;
    toe.settlement_per_volumetric_strain[i] = 1.0 * share;
    toe.settlement_per_shear_strain[i] = 0.2 * share;
    toe.displacement_per_volumetric_strain[i] = 0.2 * share;
    toe.displacement_per_shear_strain[i] = 2.0 * share;
  }
  p.erosion_scale = 1.0;
  p.discharge_shape_factor = 5.0;
  p.total_fines_m2 = 2.0 * 20.0 * (1.0 - 0.375) * 0.4;  // the cells hold half the section's fines
  p.head_lag_s = 5.0 * 86400.0;
  p.strain_lag_s = 10.0 * 86400.0;
  p.initial_head_m = 4.0;
  return p;
}

// The C struct of C++ parameters: the inverse of the ABI's mapping, written apart from it.
inline suffusion_dam_params to_c(const suffusion::DamModelParams& p) {
  using namespace suffusion;
  suffusion_dam_params c{};
  c.initial_porosity = p.soil.initial_porosity;
  c.initial_fines_content = p.soil.initial_fines_content;
  c.permeability_law = p.soil.permeability.law == PermeabilityLaw::porosity ? SUFFUSION_PERMEABILITY_POROSITY
                                                                           : SUFFUSION_PERMEABILITY_FINES_CONTENT;
  c.permeability_m_s = p.soil.permeability.initial_m_s;
  c.pore_geometry_index = p.soil.permeability.pore_geometry_index;
  c.porosity_exponent = p.soil.permeability.porosity_exponent;
  c.solid_fraction_exponent = p.soil.permeability.solid_fraction_exponent;
  const ResidualFinesErosionParams& e = p.soil.erosion;
  c.residual_fines_erosion = {e.rate_coefficient, e.velocity_exponent, e.stress_exponent, e.reference_stress_Pa,
                              e.residual_fines_content};
  copy_to_c(critical_state_parameters, p.soil.critical_state, c.soil);
  c.suffusion_strains = p.soil.suffusion_strains ? 1 : 0;
  c.cell_count = p.cell_count;
  for (int i = 0; i < dam_max_cells; ++i) {
    const DamCellParams& cell = p.cells[i];
    c.cells[i] = {cell.gradient_per_head, cell.resistance_share, cell.mean_stress_Pa, cell.deviatoric_stress_Pa,
                  cell.area_m2};
  }
  c.point_count = p.point_count;
  for (int j = 0; j < dam_max_points; ++j) {
    const DamPointParams& from = p.points[j];
    suffusion_dam_point_params& to = c.points[j];
    to.settlement_per_head = from.settlement_per_head;
    to.displacement_per_head = from.displacement_per_head;
    to.piezometer_per_head = from.piezometer_per_head;
    std::copy(from.settlement_per_volumetric_strain.begin(), from.settlement_per_volumetric_strain.end(),
              to.settlement_per_volumetric_strain);
    std::copy(from.settlement_per_shear_strain.begin(), from.settlement_per_shear_strain.end(),
              to.settlement_per_shear_strain);
    std::copy(from.displacement_per_volumetric_strain.begin(), from.displacement_per_volumetric_strain.end(),
              to.displacement_per_volumetric_strain);
    std::copy(from.displacement_per_shear_strain.begin(), from.displacement_per_shear_strain.end(),
              to.displacement_per_shear_strain);
    to.fines_cell = from.fines_cell;
  }
  c.erosion_scale = p.erosion_scale;
  c.discharge_shape_factor = p.discharge_shape_factor;
  c.total_fines_m2 = p.total_fines_m2;
  c.head_lag_s = p.head_lag_s;
  c.strain_lag_s = p.strain_lag_s;
  c.initial_head_m = p.initial_head_m;
  return c;
}

}  // namespace dam_test
