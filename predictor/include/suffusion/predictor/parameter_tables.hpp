// The parameter tables of the element model (parameter_table.hpp says what an entry holds):
// the erosion law (thesis Eqs 6.1, 6.2), the critical-state model (Eqs 6.31-6.40), the
// permeability laws (Eqs 6.16, 7.10) and the element's initial state. Each C++ member and each
// C ABI field of these structs has exactly one entry (tests/predictor checks it).
//
// Defaults are the thesis Table 6.4 set (HK-CDG), with zeta, f_th and R_d, which the table does
// not give, as docs/critical-state-model.md chooses them. The erosion law has no defaults: a
// parameter file must give it in the units of its fit.
#pragma once

#include <numbers>

#include "suffusion/predictor.h"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/element_model.hpp"
#include "suffusion/predictor/erosion_thesis.hpp"
#include "suffusion/predictor/parameter_table.hpp"
#include "suffusion/predictor/permeability.hpp"

namespace suffusion {

namespace parameter_ranges {
inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr AcceptedRange positive{0.0, inf, false, false};
inline constexpr AcceptedRange non_negative{0.0, inf, true, false};
inline constexpr AcceptedRange finite{-inf, inf, false, false};
inline constexpr AcceptedRange fraction_below_one{0.0, 1.0, true, false};
inline constexpr AcceptedRange open_unit{0.0, 1.0, false, false};
inline constexpr AcceptedRange closed(double min, double max) { return {min, max, true, true}; }
inline constexpr AcceptedRange left_open(double min, double max) { return {min, max, false, true}; }
inline constexpr AcceptedRange open(double min, double max) { return {min, max, false, false}; }
inline constexpr FitBounds not_fitted{};
}  // namespace parameter_ranges

using ErosionParameterEntry = Parameter<ThesisErosionParams, suffusion_erosion_params>;
using CriticalStateParameterEntry = Parameter<CriticalStateParams, suffusion_soil_params>;
using PermeabilityParameterEntry = Parameter<PermeabilityParams, suffusion_params>;
using ElementParameterEntry = Parameter<ElementParams, suffusion_params>;

// clang-format off
inline constexpr ErosionParameterEntry erosion_parameters[] = {
    {"erosion.lambda_e", "erosion.rate_coefficient", &ThesisErosionParams::rate_coefficient,
     &suffusion_erosion_params::rate_coefficient, "[time]^-1 [velocity]^-a_e", "s^-1 (m/s)^-a_e",
     FileScale::erosion_rate, 1.0, required_parameter, parameter_ranges::positive, {1e-3, 1e6, true},
     "rate coefficient lambda_e", "thesis Eq 6.1"},
    {"erosion.a_e", "erosion.velocity_exponent", &ThesisErosionParams::velocity_exponent,
     &suffusion_erosion_params::velocity_exponent, "-", "-", FileScale::fixed, 1.0, required_parameter,
     parameter_ranges::non_negative, {0.0, 3.0, false}, "velocity exponent a_e", "thesis Eq 6.1"},
    {"erosion.b_e", "erosion.stress_exponent", &ThesisErosionParams::stress_exponent,
     &suffusion_erosion_params::stress_exponent, "-", "-", FileScale::fixed, 1.0, required_parameter,
     parameter_ranges::finite, {-3.0, 3.0, false}, "stress exponent b_e", "thesis Eq 6.1"},
    {"erosion.p_ref", "erosion.reference_stress_Pa", &ThesisErosionParams::reference_stress_Pa,
     &suffusion_erosion_params::reference_stress_Pa, "kPa", "Pa", FileScale::fixed, units::kilopascal,
     required_parameter, parameter_ranges::positive, parameter_ranges::not_fitted,
     "reference stress p_ref (held by the fits)", "thesis Eq 6.1"},
    {"erosion.m_0", "erosion.max_final_loss", &ThesisErosionParams::max_final_loss,
     &suffusion_erosion_params::max_final_loss, "[mass_loss]", "-", FileScale::mass_loss, 1.0,
     required_parameter, parameter_ranges::positive, {1e-3, 1.0, true},
     "final-loss ceiling m_0 (a fit keeps it to at most all the fines)", "thesis Eq 6.2"},
    {"erosion.L_1", "erosion.stress_coefficient", &ThesisErosionParams::stress_coefficient,
     &suffusion_erosion_params::stress_coefficient, "-", "-", FileScale::fixed, 1.0, required_parameter,
     parameter_ranges::finite, {-3.0, 3.0, false}, "mean-stress coefficient L_1", "thesis Eq 6.2"},
    {"erosion.L_2", "erosion.stress_ratio_coefficient", &ThesisErosionParams::stress_ratio_coefficient,
     &suffusion_erosion_params::stress_ratio_coefficient, "-", "-", FileScale::fixed, 1.0, required_parameter,
     parameter_ranges::finite, {-3.0, 5.0, false}, "stress-ratio coefficient L_2", "thesis Eq 6.2"},
    {"erosion.c_e", "erosion.stress_ratio_exponent", &ThesisErosionParams::stress_ratio_exponent,
     &suffusion_erosion_params::stress_ratio_exponent, "-", "-", FileScale::fixed, 1.0, required_parameter,
     parameter_ranges::non_negative, {0.1, 10.0, true}, "stress-ratio exponent c_e", "thesis Eq 6.2"},
    {"erosion.onset_steepness", "erosion.onset_steepness_s_m", &ThesisErosionParams::onset_steepness_s_m,
     &suffusion_erosion_params::onset_steepness_s_m, "[velocity]^-1", "s/m", FileScale::per_velocity, 1.0,
     required_parameter, parameter_ranges::positive, {1.0, 1e5, true},
     "onset steepness s > 0 of 1 + exp(-s (v_f - v_fc)), m_inf rising with v_f (a fit searches an "
     "onset over 1 m/s to 10 um/s)", "thesis Eq 6.2"},
    {"erosion.v_fc", "erosion.critical_velocity_m_s", &ThesisErosionParams::critical_velocity_m_s,
     &suffusion_erosion_params::critical_velocity_m_s, "[velocity]", "m/s", FileScale::velocity, 1.0,
     required_parameter, parameter_ranges::non_negative, {0.0, 0.1, false}, "critical seepage velocity v_fc",
     "thesis Eq 6.2"},
};

inline constexpr CriticalStateParameterEntry critical_state_parameters[] = {
    {"critical_state.K_0", "soil.bulk_modulus_ref_Pa", &CriticalStateParams::bulk_modulus_ref_Pa,
     &suffusion_soil_params::bulk_modulus_ref_Pa, "MPa", "Pa", FileScale::fixed, units::megapascal, 50.0e6,
     parameter_ranges::positive, parameter_ranges::not_fitted,
     "bulk modulus reference K_0 (a fit keeps K_0/G_0)", "thesis Eq 6.32"},
    {"critical_state.G_0", "soil.shear_modulus_ref_Pa", &CriticalStateParams::shear_modulus_ref_Pa,
     &suffusion_soil_params::shear_modulus_ref_Pa, "MPa", "Pa", FileScale::fixed, units::megapascal, 16.7e6,
     parameter_ranges::positive, {0.1, 1000.0, false}, "shear modulus reference G_0", "thesis Eq 6.31"},
    {"critical_state.n", "soil.elastic_exponent", &CriticalStateParams::elastic_exponent,
     &suffusion_soil_params::elastic_exponent, "-", "-", FileScale::fixed, 1.0, 0.95,
     parameter_ranges::non_negative, parameter_ranges::not_fitted, "elastic exponent n", "thesis Eqs 6.31-6.32"},
    {"critical_state.n_p", "soil.peak_interlocking", &CriticalStateParams::peak_interlocking,
     &suffusion_soil_params::peak_interlocking, "-", "-", FileScale::fixed, 1.0, 1.0,
     parameter_ranges::non_negative, {0.0, 5.0, false}, "peak interlocking n_p", "thesis Eq 6.34"},
    {"critical_state.n_d", "soil.dilatancy_interlocking", &CriticalStateParams::dilatancy_interlocking,
     &suffusion_soil_params::dilatancy_interlocking, "-", "-", FileScale::fixed, 1.0, 1.0,
     parameter_ranges::non_negative, {0.0, 10.0, false}, "phase-transformation interlocking n_d",
     "thesis Eq 6.35"},
    {"critical_state.A_d", "soil.dilatancy_magnitude", &CriticalStateParams::dilatancy_magnitude,
     &suffusion_soil_params::dilatancy_magnitude, "-", "-", FileScale::fixed, 1.0, 0.35,
     parameter_ranges::non_negative, {0.0, 5.0, false}, "dilatancy magnitude A_d", "thesis Eq 6.38"},
    {"critical_state.d", "soil.dilatancy_rate", &CriticalStateParams::dilatancy_rate,
     &suffusion_soil_params::dilatancy_rate, "-", "-", FileScale::fixed, 1.0, 18.0,
     parameter_ranges::non_negative, parameter_ranges::not_fitted, "dilatancy rate d", "thesis Eq 6.38"},
    {"critical_state.phi_c", "soil.critical_friction_angle_rad", &CriticalStateParams::critical_friction_angle,
     &suffusion_soil_params::critical_friction_angle_rad, "deg", "rad", FileScale::fixed, units::degree,
     40.5 * std::numbers::pi / 180.0, parameter_ranges::open(0.0, 90.0), {10.0, 50.0, false},
     "critical friction angle phi_c", "thesis Eqs 6.34-6.37"},
    {"critical_state.e_hc_cr0", "soil.coarse_critical_void_ratio", &CriticalStateParams::coarse_critical_void_ratio,
     &suffusion_soil_params::coarse_critical_void_ratio, "-", "-", FileScale::fixed, 1.0, 0.776,
     parameter_ranges::positive, {0.3, 2.0, false}, "critical void ratio of the pure coarse skeleton e_hc,cr0",
     "thesis Eq 6.40"},
    {"critical_state.e_hf_cr0", "soil.fine_critical_void_ratio", &CriticalStateParams::fine_critical_void_ratio,
     &suffusion_soil_params::fine_critical_void_ratio, "-", "-", FileScale::fixed, 1.0, 0.87,
     parameter_ranges::positive, parameter_ranges::not_fitted, "critical void ratio of the pure fines e_hf,cr0",
     "thesis Eq 6.40"},
    {"critical_state.lambda", "soil.csl_slope", &CriticalStateParams::csl_slope, &suffusion_soil_params::csl_slope,
     "-", "-", FileScale::fixed, 1.0, 0.03, parameter_ranges::non_negative, {0.0, 0.5, false},
     "critical-state line slope lambda", "thesis Eq 6.33"},
    {"critical_state.xi", "soil.csl_exponent", &CriticalStateParams::csl_exponent,
     &suffusion_soil_params::csl_exponent, "-", "-", FileScale::fixed, 1.0, 0.45, parameter_ranges::non_negative,
     parameter_ranges::not_fitted, "critical-state line exponent xi", "thesis Eq 6.33"},
    {"critical_state.a", "soil.fines_filling", &CriticalStateParams::fines_filling,
     &suffusion_soil_params::fines_filling, "-", "-", FileScale::fixed, 1.0, 0.751, parameter_ranges::finite,
     parameter_ranges::not_fitted, "fines filling coefficient a", "thesis Eq 6.40"},
    {"critical_state.m", "soil.size_ratio_exponent", &CriticalStateParams::size_ratio_exponent,
     &suffusion_soil_params::size_ratio_exponent, "-", "-", FileScale::fixed, 1.0, 0.474, parameter_ranges::finite,
     parameter_ranges::not_fitted, "size-ratio exponent m", "thesis Eq 6.40"},
    {"critical_state.zeta", "soil.transition_sharpness", &CriticalStateParams::transition_sharpness,
     &suffusion_soil_params::transition_sharpness, "-", "-", FileScale::fixed, 1.0, 20.0,
     parameter_ranges::non_negative, parameter_ranges::not_fitted,
     "transition sharpness zeta (not in Table 6.4; docs/critical-state-model.md)", "thesis Eq 6.40"},
    {"critical_state.f_th", "soil.threshold_fines_content", &CriticalStateParams::threshold_fines_content,
     &suffusion_soil_params::threshold_fines_content, "-", "-", FileScale::fixed, 1.0, 0.30,
     parameter_ranges::fraction_below_one, parameter_ranges::not_fitted,
     "threshold fines content f_th (not in Table 6.4)", "thesis Eq 6.40"},
    {"critical_state.R_d", "soil.size_ratio", &CriticalStateParams::size_ratio, &suffusion_soil_params::size_ratio,
     "-", "-", FileScale::fixed, 1.0, 12.5, parameter_ranges::positive, parameter_ranges::not_fitted,
     "mean coarse / mean fine size ratio R_d (not in Table 6.4)", "thesis Eq 6.40"},
};

// The conductivity k_0 of a scene may also come from the printed law's coefficient
// (permeability.k_ref of element scenes); the law itself is a choice, not a number.
inline constexpr PermeabilityParameterEntry permeability_parameters[] = {
    {"permeability.k0", "permeability_m_s", &PermeabilityParams::initial_m_s, &suffusion_params::permeability_m_s,
     "m/s", "m/s", FileScale::fixed, units::metre_per_second, 7.5e-5, parameter_ranges::left_open(0.0, 1.0),
     parameter_ranges::not_fitted, "initial hydraulic conductivity k_0 (give k0 or k_ref, not both)",
     "thesis Eqs 6.16, 7.10"},
    {"permeability.m_k", "pore_geometry_index", &PermeabilityParams::pore_geometry_index,
     &suffusion_params::pore_geometry_index, "-", "-", FileScale::fixed, 1.0, 4.0,
     parameter_ranges::closed(0.0, 20.0), parameter_ranges::not_fitted,
     "pore geometry index m_k (law = fines_content only)", "thesis Eq 6.16"},
    {"permeability.k1", "porosity_exponent", &PermeabilityParams::porosity_exponent,
     &suffusion_params::porosity_exponent, "-", "-", FileScale::fixed, 1.0, 3.0, parameter_ranges::closed(0.0, 20.0),
     parameter_ranges::not_fitted, "porosity exponent k_1 (law = porosity only; thesis Table 7.1: 3)",
     "thesis Eq 7.10"},
    {"permeability.k2", "solid_fraction_exponent", &PermeabilityParams::solid_fraction_exponent,
     &suffusion_params::solid_fraction_exponent, "-", "-", FileScale::fixed, 1.0, 2.0,
     parameter_ranges::closed(0.0, 20.0), parameter_ranges::not_fitted,
     "solid-fraction exponent k_2 (law = porosity only; thesis Table 7.1: 2)", "thesis Eq 7.10"},
};

inline constexpr ElementParameterEntry element_parameters[] = {
    {"sample.fines_content", "initial_fines_content", &ElementParams::initial_fines_content,
     &suffusion_params::initial_fines_content, "-", "-", FileScale::fixed, 1.0, 0.35, parameter_ranges::open_unit,
     parameter_ranges::not_fitted, "initial fines content f_c0: mass of fines / mass of solids", "thesis Table 6.4 (0.35)"},
    {"sample.void_ratio", "initial_void_ratio", &ElementParams::initial_void_ratio,
     &suffusion_params::initial_void_ratio, "-", "-", FileScale::fixed, 1.0, 0.53, parameter_ranges::open(0.1, 2.97),
     parameter_ranges::not_fitted,
     "initial void ratio e_0 (of a soil: above 0.1; below 2.97, where Eqs 6.31-6.32 give a stiffness that falls with e)",
     "thesis Table 6.4 (0.53)"},
    {"stress.confining", "confining_stress_Pa", &ElementParams::confining_stress_Pa,
     &suffusion_params::confining_stress_Pa, "kPa", "Pa", FileScale::fixed, units::kilopascal, 50.0e3,
     parameter_ranges::left_open(0.0, 1.0e4), parameter_ranges::not_fitted,
     "effective radial stress sigma'_r at time 0 (compression positive)", "thesis Eqs 6.24-6.26"},
    {"stress.deviatoric", "deviatoric_stress_Pa", &ElementParams::deviatoric_stress_Pa,
     &suffusion_params::deviatoric_stress_Pa, "kPa", "Pa", FileScale::fixed, units::kilopascal, 0.0,
     parameter_ranges::closed(0.0, 1.0e4), parameter_ranges::not_fitted,
     "deviatoric stress q = sigma'_a - sigma'_r at time 0", "thesis Eqs 6.24-6.26"},
    {"failure.shear_strain", "failure_shear_strain", &ElementParams::failure_shear_strain,
     &suffusion_params::failure_shear_strain, "-", "-", FileScale::fixed, 1.0, 0.10, parameter_ranges::open_unit,
     parameter_ranges::not_fitted, "shear strain eps_d at which the sample counts as failed", "not in the thesis"},
};
// clang-format on

// The entry of `key` in `table`, or nullptr.
template <class Cpp, class C, std::size_t N>
constexpr const Parameter<Cpp, C>* find_parameter(const Parameter<Cpp, C> (&table)[N], const char* key) {
  for (const Parameter<Cpp, C>& p : table) {
    const char* a = p.key;
    const char* b = key;
    while (*a != '\0' && *a == *b) ++a, ++b;
    if (*a == *b) return &p;
  }
  return nullptr;
}

// A file value of `p` in SI, for a file whose [units] are `units` and whose lambda_e comes with
// velocity exponent `velocity_exponent` (the operations in the order the loaders always used).
template <class Cpp, class C>
double file_value_to_si(const Parameter<Cpp, C>& p, double value, const FileUnits& units,
                        double velocity_exponent) {
  switch (p.scale) {
    case FileScale::fixed: return value * p.to_si;
    case FileScale::erosion_rate: return value / units.time_s * std::pow(units.velocity_m_s, -velocity_exponent);
    case FileScale::per_velocity: return value / units.velocity_m_s;
    case FileScale::velocity: return value * units.velocity_m_s;
    case FileScale::mass_loss: return value * units.mass_loss;
  }
  return value;
}

}  // namespace suffusion
