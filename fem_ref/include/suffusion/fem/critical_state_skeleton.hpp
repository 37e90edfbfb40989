// The critical-state model of the predictor (critical_state_tensor.hpp: thesis Eqs 6.31-6.39
// for a general stress state) as the skeleton's tangent at a Gauss point in plane strain: the
// stress increment (xx, yy, xy, zz) per in-plane strain increment (xx, yy, gamma_xy), tension
// positive as inside the FEM (the predictor is compression positive: both signs flip, the
// tangent does not). The model's increment is linear in the strain increment at a given state,
// so this tangent is exact for a step that starts there; the stress is carried along it over
// the step (erosion_element.hpp), which is first order in the step like the strains of erosion.
//
// The moduli vanish with p' (Eqs 6.31-6.32); below minimum_mean_stress_Pa (the ground surface,
// a point unloaded by the seepage) the tangent is the one at that p', with the same stress
// deviator, so that the skeleton keeps a stiffness there.
#pragma once

#include <Eigen/Core>

#include "suffusion/fem/erosion_element.hpp"
#include "suffusion/predictor/critical_state.hpp"

namespace suffusion::fem {

// The predictor's stress tensor (compression positive) of a point's in-plane stress (xx, yy, xy)
// and out-of-plane stress, tension positive.
Eigen::Matrix3d compression_tensor(const Eigen::Vector3d& in_plane_stress_Pa, double out_of_plane_stress_Pa);

SkeletonTangent critical_state_tangent(const CriticalStateParams& params, const Eigen::Vector3d& in_plane_stress_Pa,
                                       double out_of_plane_stress_Pa, double void_ratio, double fines_content,
                                       double minimum_mean_stress_Pa);

}  // namespace suffusion::fem
