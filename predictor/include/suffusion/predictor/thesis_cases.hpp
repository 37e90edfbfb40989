// The thesis' element cases: the laboratory tests GS-C-1, 5, 6 of §6.4 and the eleven CFD-DEM
// suffusion cases of thesis Table 6.2 (HK-CDG, f_c0 = 0.35, coarse 1.2 mm /
// fine 0.2 mm), as element-model runs at constant hydraulic gradient: the data behind the
// §6.2.2 comparison (`suffusion report thesis`, tests/predictor/thesis_cases_test.cpp).
#pragma once

#include <array>

#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

struct ThesisCase {
  int number;           // row of Table 6.2
  double gradient;      // i [-]
  double mean_stress_Pa;  // p'
  double stress_ratio;  // eta = q/p'
  double void_ratio;    // e_0 (0.335 where the table leaves it blank, as in row 4)
  double duration_s;    // simulated time
};

inline constexpr std::array<ThesisCase, 11> thesis_table_6_2_cases{{
    {1, 2.0, 50e3, 0.0, 0.335, 8.5},   {2, 3.0, 50e3, 0.0, 0.335, 8.5},
    {3, 4.0, 50e3, 0.0, 0.335, 8.5},   {4, 8.0, 50e3, 0.0, 0.335, 8.5},
    {5, 12.0, 50e3, 0.0, 0.335, 8.5},  {6, 4.0, 100e3, 0.0, 0.332, 8.5},
    {7, 4.0, 150e3, 0.0, 0.328, 8.5},  {8, 4.0, 200e3, 0.0, 0.326, 8.5},
    {9, 4.0, 50e3, 0.3, 0.321, 8.5},   {10, 4.0, 50e3, 0.5, 0.325, 12.0},
    {11, 4.0, 50e3, 0.75, 0.335, 12.5},
}};

// The element model of a case: erosion law of Table 6.3, critical-state model of Table 6.4
// with R_d = 6 (the CFD-DEM size ratio 1.2 / 0.2 mm), k_0 = 2.1e-3 m/s (Table 6.2 read in m/s)
// with Eq 6.16 and m_k = 4 (Table 6.4).
ElementParams thesis_case_params(const ThesisCase& c);

// The laboratory tests of §6.4 (Chang & Zhang, HK-CDG, sigma'_r = 50 kPa; q = 0, 100, 150 kPa
// for GS-C-1, 5, 6): erosion law and critical-state model of Table 6.4, f_c0 = 0.35,
// e_0 = 0.53, Eq 6.16 as printed with k_ref = 7.5e-5 m/s and m_k = 4 (initial k = 3.3e-6 m/s;
// docs/erosion-laws.md). The same set as configs/scenes/element/gs-c-*.toml.
inline constexpr double thesis_laboratory_confining_Pa = 50e3;
ElementParams thesis_laboratory_params(double deviatoric_stress_Pa);

}  // namespace suffusion
