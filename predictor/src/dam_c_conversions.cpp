// The dam model's C structs and their C++ counterparts (dam_c_conversions.hpp).
#include "dam_c_conversions.hpp"

#include <algorithm>
#include <cstddef>

#include "suffusion/predictor/parameter_tables.hpp"

namespace suffusion::dam_c {

namespace {

static_assert(SUFFUSION_DAM_MAX_CELLS == dam_max_cells && SUFFUSION_DAM_MAX_POINTS == dam_max_points);

static_assert(same_size<suffusion_dam_reading, DamReading>);
static_assert(offsetof(suffusion_dam_reading, time_s) == offsetof(DamReading, time_s) &&
              offsetof(suffusion_dam_reading, head_m) == offsetof(DamReading, head_m));
static_assert(same_size<suffusion_dam_settings, DamSettings>);
static_assert(offsetof(suffusion_dam_settings, max_step_s) == offsetof(DamSettings, max_step_s) &&
              offsetof(suffusion_dam_settings, calibrated_head_min_m) == offsetof(DamSettings, calibrated_head_min_m) &&
              offsetof(suffusion_dam_settings, calibrated_head_max_m) == offsetof(DamSettings, calibrated_head_max_m) &&
              offsetof(suffusion_dam_settings, max_erosion_per_step) == offsetof(DamSettings, max_erosion_per_step));
static_assert(same_size<suffusion_dam_output, DamOutput>);
#define SUFFUSION_SAME_OFFSET(field) offsetof(suffusion_dam_output, field) == offsetof(DamOutput, field)
static_assert(SUFFUSION_SAME_OFFSET(time_s) && SUFFUSION_SAME_OFFSET(head_m) &&
              SUFFUSION_SAME_OFFSET(cell_fines_content) && SUFFUSION_SAME_OFFSET(cell_porosity) &&
              SUFFUSION_SAME_OFFSET(cell_gradient) && SUFFUSION_SAME_OFFSET(cell_volumetric_strain) &&
              SUFFUSION_SAME_OFFSET(cell_shear_strain) && SUFFUSION_SAME_OFFSET(settlement_m) &&
              SUFFUSION_SAME_OFFSET(horizontal_displacement_m) && SUFFUSION_SAME_OFFSET(piezometer_head_m) &&
              SUFFUSION_SAME_OFFSET(fines_content) && SUFFUSION_SAME_OFFSET(eroded_fraction) &&
              SUFFUSION_SAME_OFFSET(discharge_m2_s) && SUFFUSION_SAME_OFFSET(flags));
#undef SUFFUSION_SAME_OFFSET

template <std::size_t N>
void copy_array(const double (&from)[N], std::array<double, N>& to) {
  std::copy(std::begin(from), std::end(from), to.begin());
}

}  // namespace

const DamReading* as_cpp(const suffusion_dam_reading* r) { return reinterpret_cast<const DamReading*>(r); }
DamOutput* as_cpp(suffusion_dam_output* o) { return reinterpret_cast<DamOutput*>(o); }

DamModelParams to_cpp(const suffusion_dam_params& c) {
  DamModelParams p;
  DamSoilParams& soil = p.soil;
  soil.initial_porosity = c.initial_porosity;
  soil.initial_fines_content = c.initial_fines_content;
  soil.permeability = {c.permeability_law == SUFFUSION_PERMEABILITY_POROSITY ? PermeabilityLaw::porosity
                                                                             : PermeabilityLaw::fines_content,
                       c.permeability_m_s, c.pore_geometry_index, c.porosity_exponent, c.solid_fraction_exponent};
  const suffusion_residual_fines_erosion_params& e = c.residual_fines_erosion;
  soil.erosion = {e.rate_coefficient, e.velocity_exponent, e.stress_exponent, e.reference_stress_Pa,
                  e.residual_fines_content};
  copy_to_cpp(critical_state_parameters, c.soil, soil.critical_state);
  soil.suffusion_strains = c.suffusion_strains != 0;
  p.cell_count = c.cell_count;
  for (int i = 0; i < dam_max_cells; ++i) {
    const suffusion_dam_cell_params& cell = c.cells[i];
    p.cells[i] = {cell.gradient_per_head, cell.resistance_share, cell.mean_stress_Pa, cell.deviatoric_stress_Pa,
                  cell.area_m2};
  }
  p.point_count = c.point_count;
  for (int j = 0; j < dam_max_points; ++j) {
    const suffusion_dam_point_params& from = c.points[j];
    DamPointParams& to = p.points[j];
    to.settlement_per_head = from.settlement_per_head;
    to.displacement_per_head = from.displacement_per_head;
    to.piezometer_per_head = from.piezometer_per_head;
    copy_array(from.settlement_per_volumetric_strain, to.settlement_per_volumetric_strain);
    copy_array(from.settlement_per_shear_strain, to.settlement_per_shear_strain);
    copy_array(from.displacement_per_volumetric_strain, to.displacement_per_volumetric_strain);
    copy_array(from.displacement_per_shear_strain, to.displacement_per_shear_strain);
    to.fines_cell = from.fines_cell;
  }
  p.erosion_scale = c.erosion_scale;
  p.discharge_shape_factor = c.discharge_shape_factor;
  p.total_fines_m2 = c.total_fines_m2;
  p.head_lag_s = c.head_lag_s;
  p.strain_lag_s = c.strain_lag_s;
  p.initial_head_m = c.initial_head_m;
  return p;
}

ParameterCheck check_c(const suffusion_dam_params& c, const DamModelParams& p, const DamSettings& settings) {
  if (c.permeability_law != SUFFUSION_PERMEABILITY_FINES_CONTENT && c.permeability_law != SUFFUSION_PERMEABILITY_POROSITY) {
    return ParameterProblem{"permeability_law", static_cast<double>(c.permeability_law),
                            "0 (fines content, Eq 6.16) or 1 (porosity, Eq 7.10)"};
  }
  if (auto e = check(p)) return e;
  return check(settings);
}


DamSettings to_cpp(const suffusion_dam_settings* settings) {
  suffusion_dam_settings chosen;
  suffusion_dam_default_settings(&chosen);
  if (settings != nullptr) chosen = *settings;
  return {chosen.max_step_s, chosen.calibrated_head_min_m, chosen.calibrated_head_max_m, chosen.max_erosion_per_step};
}

}  // namespace suffusion::dam_c
