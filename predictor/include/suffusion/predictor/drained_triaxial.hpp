// Strain-controlled drained triaxial compression with the critical-state model: the radial
// stress is held constant while the axial strain grows, as in the calibration tests of
// thesis §6.4 and §6.6. A driver for tests, calibration and charts; it allocates its result.
//
// Each increment solves d sigma_r = d p' - d q / 3 = 0 for the radial strain with the
// invariant tangent (critical_state.hpp), evaluated at the midpoint of the increment
// (second-order Runge-Kutta).
#pragma once

#include <vector>

#include "suffusion/predictor/critical_state.hpp"

namespace suffusion {

struct TriaxialPoint {
  double axial_strain = 0.0;       // eps_a, compression positive
  double volumetric_strain = 0.0;  // eps_v, > 0 contracts
  double mean_stress_Pa = 0.0;     // p'
  double deviatoric_stress_Pa = 0.0;  // q
  double void_ratio = 0.0;         // e
};

// From the isotropic state `initial` (its q is ignored) to `max_axial_strain` in `steps`
// equal increments; returns steps + 1 points, the first being the initial state.
std::vector<TriaxialPoint> drained_triaxial(const CriticalStateParams& params,
                                            const SoilState& initial, double max_axial_strain,
                                            int steps);

}  // namespace suffusion
