#include "suffusion/predictor/drained_triaxial.hpp"

namespace suffusion {

namespace {

struct Rates {
  double radial_strain;  // d eps_r per d eps_a
  double mean_stress;    // d p' per d eps_a
  double deviatoric;     // d q per d eps_a
  double volumetric;     // d eps_v per d eps_a
};

// Per unit axial strain, with d sigma_r = 0.
Rates rates(const CriticalStateParams& params, const SoilState& state) {
  const InvariantTangent t = invariant_tangent(params, state);
  // d sigma_r = alpha d eps_v + beta d eps_d, with d eps_v = 1 + 2 x, d eps_d = 2 (1 - x) / 3.
  const double alpha = t.p_v - t.q_v / 3.0;
  const double beta = t.p_d - t.q_d / 3.0;
  const double x = -(alpha + 2.0 * beta / 3.0) / (2.0 * alpha - 2.0 * beta / 3.0);
  const double d_v = 1.0 + 2.0 * x;
  const double d_d = 2.0 * (1.0 - x) / 3.0;
  return {x, t.p_v * d_v + t.p_d * d_d, t.q_v * d_v + t.q_d * d_d, d_v};
}

SoilState advanced(const SoilState& s, const Rates& r, double d_axial) {
  SoilState next = s;
  next.mean_stress_Pa += r.mean_stress * d_axial;
  next.deviatoric_stress_Pa += r.deviatoric * d_axial;
  next.void_ratio -= (1.0 + s.void_ratio) * r.volumetric * d_axial;
  return next;
}

}  // namespace

std::vector<TriaxialPoint> drained_triaxial(const CriticalStateParams& params,
                                            const SoilState& initial, double max_axial_strain,
                                            int steps) {
  std::vector<TriaxialPoint> points;
  points.reserve(static_cast<std::size_t>(steps) + 1);
  SoilState state = initial;
  state.deviatoric_stress_Pa = 0.0;
  double axial = 0.0;
  double volumetric = 0.0;
  points.push_back({axial, volumetric, state.mean_stress_Pa, 0.0, state.void_ratio});
  const double h = max_axial_strain / steps;
  for (int k = 0; k < steps; ++k) {
    const Rates start = rates(params, state);
    const Rates mid = rates(params, advanced(state, start, 0.5 * h));
    state = advanced(state, mid, h);
    axial += h;
    volumetric += mid.volumetric * h;
    points.push_back({axial, volumetric, state.mean_stress_Pa, state.deviatoric_stress_Pa,
                      state.void_ratio});
  }
  return points;
}

}  // namespace suffusion
