// The checks of the dam model's parameters and settings: the first problem, naming the field
// of suffusion/dam.h.
#include <cmath>
#include <utility>

#include "dam_march.hpp"
#include "indexed_names.hpp"
#include "suffusion/predictor/dam_model.hpp"

namespace suffusion {

namespace {

using detail::indexed_names;

// Eqs 6.31-6.32 give a stiffness that falls with e only below e = 2.97 (critical_state.cpp);
// below e = 0.1, the plausibility bound of the scene files, (e_c/e)^n_p of Eq 6.34 overflows
// on the way to e = 0 and the peak strength is NaN (the fuzzer's subnormal phi_0).
constexpr double min_void_ratio = 0.1, max_void_ratio = 2.97;
// The shares of the path's resistance may sum to 1 up to the rounding of their sum.
constexpr double share_rounding = 1e-12;
// The stresses of a cell: the element's range (parameter_tables.hpp, stress.*).
constexpr double max_stress_Pa = 1.0e7;
// A watched point's factors: metres of movement per metre of head drop or per unit strain (the
// dam's size, at most kilometres). Beyond 1e6 a finite factor times a strain overflowed (the
// fuzzer's 1e233): the outputs stay finite below it.
constexpr double max_point_factor = 1.0e6;
// The other factors' bounds, each far beyond any dam's and chosen so that the outputs stay
// finite (k within 1e63 k_0 at the e bounds above): a gradient per metre of head of at most 1000
// (the element's largest gradient at 1 m), a cell of at most 1 km^2 and a section of at least
// 1 cm^2 of fines per metre of dam, a discharge shape factor of at most 1e6.
constexpr double max_gradient_per_head = 1.0e3, max_area_m2 = 1.0e6, min_total_fines_m2 = 1.0e-4,
                 max_discharge_shape_factor = 1.0e6;

ParameterCheck check_soil(const DamSoilParams& soil) {
  const double phi_0 = soil.initial_porosity;
  if (!(phi_0 > 0.0 && phi_0 < 1.0 && phi_0 / (1.0 - phi_0) >= min_void_ratio &&
        phi_0 / (1.0 - phi_0) < max_void_ratio)) {
    return ParameterProblem{"initial_porosity", phi_0, "a value with e_0 = value / (1 - value) in [0.1, 2.97)"};
  }
  if (auto e = require_in("initial_fines_content", soil.initial_fines_content, {0.0, 1.0, false, false})) return e;
  if (auto e = check(soil.permeability)) return e;
  if (auto e = check(soil.erosion)) return e;
  // The most eroded soil, at f_c = f_rhs, by the stable solid (Eq 7.8), with or without the
  // strains: its permeability (Eqs 6.16, 7.10) is a soil's too, and at a porosity near 1 the
  // fuzzer's f_c0 = 1 - 1e-16 raised k past any double.
  const double f_rhs = soil.erosion.residual_fines_content;
  const double solid = (1.0 - phi_0) * (1.0 - soil.initial_fines_content) / (1.0 - f_rhs);
  if (f_rhs < soil.initial_fines_content && !((1.0 - solid) / solid < max_void_ratio)) {
    return ParameterProblem{"residual_fines_erosion.residual_fines_content", f_rhs,
                            "a value whose most eroded soil (f_c = f_rhs) has e < 2.97"};
  }
  if (!soil.suffusion_strains) return std::nullopt;
  return check(soil.critical_state);
}

ParameterCheck check_cells(const DamModelParams& p) {
  if (auto e = require_in("cell_count", p.cell_count, {1.0, dam_max_cells, true, true})) return e;
  const DamSoilParams& soil = p.soil;
  const double e_0 = soil.initial_porosity / (1.0 - soil.initial_porosity);
  double shares = 0.0;
  for (int i = 0; i < p.cell_count; ++i) {
    const DamCellParams& cell = p.cells[i];
    if (auto e = require_in(indexed_names<"cells", "gradient_per_head", dam_max_cells>[i], cell.gradient_per_head,
                            {0.0, max_gradient_per_head, true, true}, "1/m")) {
      return e;
    }
    if (auto e = require_in(indexed_names<"cells", "resistance_share", dam_max_cells>[i], cell.resistance_share,
                            {0.0, 1.0 - shares + share_rounding, true, true})) {
      return e;
    }
    shares += cell.resistance_share;
    if (auto e = require_in(indexed_names<"cells", "mean_stress_Pa", dam_max_cells>[i], cell.mean_stress_Pa,
                            {0.0, max_stress_Pa, false, true}, "Pa")) {
      return e;
    }
    // Below the peak strength of the initial state, where Eq 6.41 has a finite strain.
    const double peak = soil.suffusion_strains
                            ? strength_ratios(at_stress(soil.critical_state, cell.mean_stress_Pa, 0.0), e_0,
                                              soil.initial_fines_content)
                                  .peak
                            : INFINITY;
    const bool below_peak = peak * cell.mean_stress_Pa < max_stress_Pa;
    if (auto e = require_in(indexed_names<"cells", "deviatoric_stress_Pa", dam_max_cells>[i], cell.deviatoric_stress_Pa,
                            {0.0, below_peak ? peak * cell.mean_stress_Pa : max_stress_Pa, true, !below_peak},
                            "Pa")) {
      return e;
    }
    if (auto e = require_positive(indexed_names<"cells", "area_m2", dam_max_cells>[i], cell.area_m2)) return e;
    if (auto e = require_in(indexed_names<"cells", "area_m2", dam_max_cells>[i], cell.area_m2,
                            {0.0, max_area_m2, false, true}, "m^2")) {
      return e;
    }
  }
  return std::nullopt;
}

ParameterCheck check_points(const DamModelParams& p) {
  if (auto e = require_in("point_count", p.point_count, {0.0, dam_max_points, true, true})) return e;
  for (int j = 0; j < p.point_count; ++j) {
    const DamPointParams& point = p.points[j];
    const std::pair<const char*, double> factors[] = {
        {indexed_names<"points", "settlement_per_head", dam_max_points>[j], point.settlement_per_head},
        {indexed_names<"points", "displacement_per_head", dam_max_points>[j], point.displacement_per_head},
        {indexed_names<"points", "piezometer_per_head", dam_max_points>[j], point.piezometer_per_head},
    };
    for (const auto& [name, value] : factors) {
      if (auto e = require_in(name, value, {-max_point_factor, max_point_factor, true, true})) return e;
    }
    const std::pair<const char*, const std::array<double, dam_max_cells>*> weights[] = {
        {indexed_names<"points", "settlement_per_volumetric_strain", dam_max_points>[j],
         &point.settlement_per_volumetric_strain},
        {indexed_names<"points", "settlement_per_shear_strain", dam_max_points>[j], &point.settlement_per_shear_strain},
        {indexed_names<"points", "displacement_per_volumetric_strain", dam_max_points>[j],
         &point.displacement_per_volumetric_strain},
        {indexed_names<"points", "displacement_per_shear_strain", dam_max_points>[j],
         &point.displacement_per_shear_strain},
    };
    for (const auto& [name, values] : weights) {
      for (int i = 0; i < p.cell_count; ++i) {
        if (!(std::fabs((*values)[i]) <= max_point_factor)) {
          return ParameterProblem{name, (*values)[i], "-1e6 <= value <= 1e6 in every entry"};
        }
      }
    }
    if (auto e = require_in(indexed_names<"points", "fines_cell", dam_max_points>[j], point.fines_cell,
                            {-1.0, p.cell_count - 1.0, true, true})) {
      return e;
    }
  }
  return std::nullopt;
}

}  // namespace

ParameterCheck check(const DamModelParams& p) {
  if (auto e = check_soil(p.soil)) return e;
  if (auto e = check_cells(p)) return e;
  if (auto e = check_points(p)) return e;
  if (auto e = require_positive("erosion_scale", p.erosion_scale)) return e;
  if (auto e = require_in("discharge_shape_factor", p.discharge_shape_factor,
                          {0.0, max_discharge_shape_factor, true, true})) {
    return e;
  }
  if (auto e = require_in("total_fines_m2", p.total_fines_m2, {min_total_fines_m2, INFINITY, true, false}, "m^2")) {
    return e;
  }
  if (auto e = require_non_negative("head_lag_s", p.head_lag_s)) return e;
  if (auto e = require_non_negative("strain_lag_s", p.strain_lag_s)) return e;
  return require_in("initial_head_m", p.initial_head_m, {0.0, dam_detail::max_head_m, true, true}, "m");
}

ParameterCheck check(const DamSettings& s) {
  if (auto e = require_positive("settings.max_step_s", s.max_step_s)) return e;
  if (auto e = require_positive("settings.max_erosion_per_step", s.max_erosion_per_step)) return e;
  if (auto e = require_finite("settings.calibrated_head_min_m", s.calibrated_head_min_m)) return e;
  if (!(s.calibrated_head_max_m >= s.calibrated_head_min_m) || !std::isfinite(s.calibrated_head_max_m)) {
    return ParameterProblem{"settings.calibrated_head_max_m", s.calibrated_head_max_m,
                            ">= settings.calibrated_head_min_m"};
  }
  return std::nullopt;
}

}  // namespace suffusion
