// The keys of a dam parameter file beside the members of DamModelParams / DamSettings they fill
// and the fields of suffusion/dam.h they become. One list, read by the schema, the reader, the
// writer, the C-header export and the messages of the model's check, so that no key is written
// one way and read another. A key is its section and its C field without the unit suffix
// (cells[i].area_m2 -> cells.area, a list over the cells); its unit is SI, named in the schema.
// The keys that are not reals (the permeability law, the flags, the point names, the counts,
// fines_cell) and the critical-state table (parameter_tables.hpp) are handled beside it.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "suffusion/common/config_schema.hpp"
#include "suffusion/element_files/parameter_keys.hpp"
#include "suffusion/predictor/dam_model.hpp"

namespace suffusion::dam_fields {

template <class Owner, class Value = double>
struct Field {
  const char* key;      // "model.erosion_scale"
  const char* unit;     // SI, as the file holds it
  config::Range range;  // of the value (of each entry of a list)
  const char* doc;
  const char* c_field;  // "erosion_scale": of suffusion_dam_params (suffusion_dam_settings for DamSettings)
  Value Owner::*member;
};

inline constexpr double infinity = std::numeric_limits<double>::infinity();
inline constexpr config::Range any{-infinity, infinity, true, true};
inline constexpr config::Range non_negative{0.0, infinity, true, true};
inline constexpr config::Range positive{0.0, infinity, false, true};
inline constexpr config::Range open_unit{0.0, 1.0, false, false};
inline constexpr config::Range exponent{0.0, 20.0, true, true};  // the permeability table's
inline constexpr config::Range head{0.0, 1e3, true, true};       // the C ABI's readings
inline constexpr config::Range stress{0.0, 1e7, false, true};    // the element's (parameter_tables.hpp)

inline const Field<DamSoilParams> soil[] = {
    {"soil.initial_porosity", "-", open_unit, "phi_0 (with e_0 = phi_0 / (1 - phi_0) < 2.97)", "initial_porosity",
     &DamSoilParams::initial_porosity},
    {"soil.initial_fines_content", "-", open_unit, "f_c0", "initial_fines_content", &DamSoilParams::initial_fines_content},
};

inline const Field<PermeabilityParams> permeability[] = {
    {"soil.permeability", "m/s", {0.0, 1.0, false, true}, "k_0: hydraulic conductivity of the initial state",
     "permeability_m_s", &PermeabilityParams::initial_m_s},
    {"soil.porosity_exponent", "-", exponent, "k_1 of Eq 7.10 (permeability_law = porosity)", "porosity_exponent",
     &PermeabilityParams::porosity_exponent},
    {"soil.solid_fraction_exponent", "-", exponent, "k_2 of Eq 7.10 (permeability_law = porosity)",
     "solid_fraction_exponent", &PermeabilityParams::solid_fraction_exponent},
    {"soil.pore_geometry_index", "-", exponent, "m_k of Eq 6.16 (permeability_law = fines_content)",
     "pore_geometry_index", &PermeabilityParams::pore_geometry_index},
};

inline const Field<ResidualFinesErosionParams> erosion[] = {
    {"erosion.rate_coefficient", "1/s/(m/s)^a_e", non_negative, "lambda_e of Eq 7.42 (0: no erosion)",
     "residual_fines_erosion.rate_coefficient", &ResidualFinesErosionParams::rate_coefficient},
    {"erosion.velocity_exponent", "-", non_negative, "a_e", "residual_fines_erosion.velocity_exponent",
     &ResidualFinesErosionParams::velocity_exponent},
    {"erosion.stress_exponent", "-", any, "b_e", "residual_fines_erosion.stress_exponent",
     &ResidualFinesErosionParams::stress_exponent},
    {"erosion.reference_stress", "Pa", positive, "p_ref", "residual_fines_erosion.reference_stress_Pa",
     &ResidualFinesErosionParams::reference_stress_Pa},
    {"erosion.residual_fines_content", "-", {0.0, 1.0, true, false}, "f_rhs: no erosion below it",
     "residual_fines_erosion.residual_fines_content", &ResidualFinesErosionParams::residual_fines_content},
};

inline const Field<DamModelParams> model[] = {
    {"model.erosion_scale", "-", positive, "multiplies lambda_e in every cell", "erosion_scale",
     &DamModelParams::erosion_scale},
    {"model.discharge_shape_factor", "-", non_negative, "S of the discharge Q = S k_0 h / R", "discharge_shape_factor",
     &DamModelParams::discharge_shape_factor},
    {"model.total_fines", "m^2", positive, "initial fines of the whole section per metre of dam", "total_fines_m2",
     &DamModelParams::total_fines_m2},
    {"model.head_lag", "s", non_negative, "tau_h: consolidation lag of the head's share (0: none)", "head_lag_s",
     &DamModelParams::head_lag_s},
    {"model.strain_lag", "s", non_negative, "tau_e: lag of the erosion strains' share (0: none)", "strain_lag_s",
     &DamModelParams::strain_lag_s},
    {"model.initial_head", "m", head, "h at time 0 of the fit (a dam scene starts at its own)", "initial_head_m",
     &DamModelParams::initial_head_m},
};

inline const Field<DamSettings> settings[] = {
    {"model.max_step", "s", positive, "largest sub-step", "max_step_s", &DamSettings::max_step_s},
    {"model.calibrated_head_min", "m", any, "heads below it are flagged (outside the fitted runs'), not refused",
     "calibrated_head_min_m", &DamSettings::calibrated_head_min_m},
    {"model.calibrated_head_max", "m", any, "heads above it are flagged, not refused", "calibrated_head_max_m",
     &DamSettings::calibrated_head_max_m},
    {"model.max_erosion_per_step", "-", positive,
     "largest share of a cell's erodible fines (f_c0 - f_rhs) a sub-step takes at its start's rate",
     "max_erosion_per_step", &DamSettings::max_erosion_per_step},
};

// Lists of one value per cell, along the flow path from the seepage point.
inline const Field<DamCellParams> cells[] = {
    {"cells.gradient_per_head", "1/m", non_negative, "a_i: hydraulic gradient per metre of head drop at k_0",
     "gradient_per_head", &DamCellParams::gradient_per_head},
    {"cells.resistance_share", "-", {0.0, 1.0, true, true}, "rho_i: share of the path's resistance at k_0 (sum <= 1)",
     "resistance_share", &DamCellParams::resistance_share},
    {"cells.mean_stress", "Pa", stress, "p', held", "mean_stress_Pa", &DamCellParams::mean_stress_Pa},
    {"cells.deviatoric_stress", "Pa", {0.0, 1e7, true, true}, "q, held (below the initial peak strength)",
     "deviatoric_stress_Pa", &DamCellParams::deviatoric_stress_Pa},
    {"cells.area", "m^2", positive, "the soil the cell stands for, per metre of dam", "area_m2", &DamCellParams::area_m2},
};

// Lists of one value per point, in the order of points.names.
inline const Field<DamPointParams> points[] = {
    {"points.settlement_per_head", "m/m", any, "c_j: settlement per metre of lagged head drop", "settlement_per_head",
     &DamPointParams::settlement_per_head},
    {"points.displacement_per_head", "m/m", any, "horizontal displacement per metre of lagged head drop",
     "displacement_per_head", &DamPointParams::displacement_per_head},
    {"points.piezometer_per_head", "-", any, "b_j: excess pore-pressure head per metre of head drop",
     "piezometer_per_head", &DamPointParams::piezometer_per_head},
};

// Flat lists, point-major: entry j * cell_count + i weighs cell i's lagged strain at point j.
using Weights = std::array<double, dam_max_cells>;
inline const Field<DamPointParams, Weights> weights[] = {
    {"points.settlement_per_volumetric_strain", "m", any, "w^v_ji: settlement per unit eps_v of a cell",
     "settlement_per_volumetric_strain", &DamPointParams::settlement_per_volumetric_strain},
    {"points.settlement_per_shear_strain", "m", any, "w^d_ji: settlement per unit eps_d of a cell",
     "settlement_per_shear_strain", &DamPointParams::settlement_per_shear_strain},
    {"points.displacement_per_volumetric_strain", "m", any, "horizontal displacement per unit eps_v of a cell",
     "displacement_per_volumetric_strain", &DamPointParams::displacement_per_volumetric_strain},
    {"points.displacement_per_shear_strain", "m", any, "horizontal displacement per unit eps_d of a cell",
     "displacement_per_shear_strain", &DamPointParams::displacement_per_shear_strain},
};

// x to 17 significant digits (config::toml_number), but -0 as -0.0: "-0" reads back, in TOML
// and in C, as the integer 0, that is +0.0.
inline std::string exact_number(double x) { return x == 0.0 && std::signbit(x) ? "-0.0" : config::toml_number(x); }

// The names of a space-separated text (points.names, quality.names).
inline std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string name; in >> name;) names.push_back(name);
  return names;
}

}  // namespace suffusion::dam_fields
