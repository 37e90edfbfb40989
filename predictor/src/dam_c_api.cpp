// The C ABI of the dam model (suffusion/dam.h) over DamModel. Only suffusion_dam_create
// allocates; no exception crosses the boundary. Readings, outputs and settings have the C++
// structs' layout (asserted below), so paths and forecast buffers pass through uncopied.
#include "suffusion/dam.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <new>
#include <type_traits>

#include "suffusion/predictor/dam_model.hpp"
#include "suffusion/predictor/parameter_tables.hpp"

struct suffusion_dam {
  suffusion::DamModel model;
};

namespace suffusion {
namespace {

static_assert(SUFFUSION_DAM_MAX_CELLS == dam_max_cells && SUFFUSION_DAM_MAX_POINTS == dam_max_points);

template <class C, class Cpp>
constexpr bool same_size = sizeof(C) == sizeof(Cpp) && alignof(C) == alignof(Cpp) &&
                           std::is_standard_layout_v<C> && std::is_standard_layout_v<Cpp> &&
                           std::is_trivially_copyable_v<Cpp>;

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

const DamReading* as_cpp(const suffusion_dam_reading* r) { return reinterpret_cast<const DamReading*>(r); }
DamOutput* as_cpp(suffusion_dam_output* o) { return reinterpret_cast<DamOutput*>(o); }

template <std::size_t N>
void copy_array(const double (&from)[N], std::array<double, N>& to) {
  std::copy(std::begin(from), std::end(from), to.begin());
}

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

// The law is an enum in C: any other number is refused, not read as one of the two.
ParameterCheck check_c(const suffusion_dam_params& c, const DamModelParams& p, const DamSettings& settings) {
  if (c.permeability_law != SUFFUSION_PERMEABILITY_FINES_CONTENT && c.permeability_law != SUFFUSION_PERMEABILITY_POROSITY) {
    return ParameterProblem{"permeability_law", static_cast<double>(c.permeability_law),
                            "0 (fines content, Eq 6.16) or 1 (porosity, Eq 7.10)"};
  }
  if (auto e = check(p)) return e;
  return check(settings);
}

}  // namespace
}  // namespace suffusion

extern "C" {

void suffusion_dam_default_settings(suffusion_dam_settings* settings) {
  if (settings == nullptr) return;
  const suffusion::DamSettings defaults;
  settings->max_step_s = defaults.max_step_s;
  settings->calibrated_head_min_m = defaults.calibrated_head_min_m;
  settings->calibrated_head_max_m = defaults.calibrated_head_max_m;
  settings->max_erosion_per_step = defaults.max_erosion_per_step;
}

suffusion_status suffusion_dam_create(const suffusion_dam_params* params, const suffusion_dam_settings* settings,
                                      suffusion_dam** dam, char* message, size_t message_size) {
  using namespace suffusion;
  if (message != nullptr && message_size > 0) message[0] = '\0';
  if (params == nullptr || dam == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  *dam = nullptr;
  suffusion_dam_settings chosen;
  suffusion_dam_default_settings(&chosen);
  if (settings != nullptr) chosen = *settings;
  const DamModelParams p = to_cpp(*params);
  const DamSettings s{chosen.max_step_s, chosen.calibrated_head_min_m, chosen.calibrated_head_max_m,
                     chosen.max_erosion_per_step};
  if (const ParameterCheck problem = check_c(*params, p, s)) {
    if (message != nullptr && message_size > 0) format_problem(*problem, message, message_size);
    return SUFFUSION_ERROR_INVALID_PARAMETER;
  }
  *dam = new (std::nothrow) suffusion_dam{DamModel(p, s)};
  return *dam != nullptr ? SUFFUSION_OK : SUFFUSION_ERROR_OUT_OF_MEMORY;
}

void suffusion_dam_destroy(suffusion_dam* dam) { delete dam; }

suffusion_status suffusion_dam_step(suffusion_dam* dam, const suffusion_dam_reading* reading,
                                    suffusion_dam_output* output) {
  if (dam == nullptr || reading == nullptr || output == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  return dam->model.step(*suffusion::as_cpp(reading), *suffusion::as_cpp(output));
}

suffusion_status suffusion_dam_forecast(const suffusion_dam* dam, const suffusion_dam_reading* path,
                                        size_t path_length, double horizon_s, double output_interval_s,
                                        suffusion_dam_output* outputs, size_t capacity, size_t* written) {
  if (dam == nullptr || outputs == nullptr || written == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  return dam->model.forecast(suffusion::as_cpp(path), path_length, horizon_s, output_interval_s,
                             suffusion::as_cpp(outputs), capacity, written);
}

suffusion_status suffusion_dam_time_to_threshold(const suffusion_dam* dam, const suffusion_dam_reading* path,
                                                 size_t path_length, double horizon_s, int quantity, int point,
                                                 double threshold, double* time_s) {
  using Quantity = suffusion::DamModel::Quantity;
  if (dam == nullptr || time_s == nullptr) return SUFFUSION_ERROR_NULL_ARGUMENT;
  if (quantity < SUFFUSION_DAM_SETTLEMENT || quantity > SUFFUSION_DAM_ERODED_FRACTION) {
    *time_s = INFINITY;
    return SUFFUSION_ERROR_INVALID_PARAMETER;
  }
  static_assert(static_cast<int>(Quantity::settlement) == SUFFUSION_DAM_SETTLEMENT &&
                static_cast<int>(Quantity::fines_content) == SUFFUSION_DAM_FINES_CONTENT &&
                static_cast<int>(Quantity::eroded_fraction) == SUFFUSION_DAM_ERODED_FRACTION);
  return dam->model.time_to_threshold(suffusion::as_cpp(path), path_length, horizon_s,
                                      static_cast<Quantity>(quantity), point, threshold, time_s);
}

size_t suffusion_dam_handle_size(void) { return sizeof(suffusion_dam); }

}  // extern "C"
