// Sign conventions and units of suffusion, stated once for every part of the product.
//
// Units: SI throughout the code (Pa, m, s, kg, m/s). Parameter sets fitted in other units
// (cm/s, minutes, percent) are converted once, where they are defined, with the factors below.
//
// Stresses and strains: compression positive (soil mechanics). p' = (sigma'_a + 2 sigma'_r)/3,
// q = sigma'_a - sigma'_r, eta = q / p'; volumetric strain eps_v > 0 is compaction.
//
// Hydraulic gradient i: positive along the flow. Seepage (superficial, Darcy) velocity
// v_f = k i >= 0 is its magnitude.
//
// Erosion: the volume exchange rate n_hat [1/s] is the volume of fines detached from the
// skeleton per unit mixture volume and time, POSITIVE for erosion. The thesis writes the
// Uzuoka-Borja law (Eq 4.5) with n_hat < 0 for erosion and its own law (Eq 6.21) with
// n_hat > 0; both are used here with n_hat > 0. From the constituent volume balances
// (erodible solid n_se, fluidised fines n_fp, stable solid n_ss) at rest:
//   d n_se / dt = -n_hat,   d n_fp / dt = +n_hat (before transport),   d n_ss / dt = 0,
// so erosion raises the porosity phi = 1 - n_ss - n_se, lowers the fines content
// f_c = n_se / (1 - phi), and attached + fluidised + discharged fines stay constant.
// The mass-loss ratio m_e (eroded fines / initial fines) is a fraction in [0, 1].
#pragma once

#include <numbers>

namespace suffusion::units {

inline constexpr double pascal = 1.0;
inline constexpr double kilopascal = 1.0e3;           // Pa
inline constexpr double megapascal = 1.0e6;           // Pa
inline constexpr double second = 1.0;
inline constexpr double minute = 60.0;                // s
inline constexpr double hour = 3600.0;                // s
inline constexpr double day = 86400.0;                // s
inline constexpr double metre_per_second = 1.0;
inline constexpr double centimetre_per_second = 1.0e-2;  // m/s
inline constexpr double kilogram_per_cubic_metre = 1.0;
inline constexpr double percent = 1.0e-2;             // fraction
inline constexpr double degree = std::numbers::pi / 180.0;  // rad

}  // namespace suffusion::units
