// Contact material of the DEM (thesis Tables 3.2, 5.2, 6.1) and the constants of a contact
// pair derived from it: effective modulus, shear modulus, radius, mass and the damping ratio
// of the restitution coefficient (Hertz-Mindlin as in LIGGGHTS `model hertz`, after Di Renzo &
// Di Maio 2004, and Tsuji et al. 1992 for the damping). SI units throughout.
#pragma once

namespace suffusion::dem {

struct Material {
  double young_modulus_Pa = 1e8;  // E (Table 3.2: 1e8; text: 1e9)
  double poisson_ratio = 0.3;     // nu
  double friction = 0.5;          // mu, Coulomb, sliding
  double restitution = 0.3;       // e, normal coefficient of restitution, 0 < e <= 1
  double rolling_friction = 0.1;  // mu_r (r_c of Tables 5.2/6.1), 0 for none
};

// What two materials in contact share: 1/E* = sum (1 - nu^2)/E, 1/G* = sum 2 (2 - nu)(1 + nu)/E,
// the smaller friction coefficients, and beta of the smaller restitution.
struct MaterialPair {
  double effective_modulus_Pa;  // E*
  double effective_shear_Pa;    // G*
  double friction;              // mu
  double rolling_friction;      // mu_r
  double damping_ratio;         // beta = ln e / sqrt(ln^2 e + pi^2) <= 0 (0: elastic)
  double shear_damping_scale;   // sqrt(4 G* / E*) = sqrt(S_t / S_n): gamma_t = gamma_n times this
};
MaterialPair material_pair(const Material& a, const Material& b);

// What a pair of bodies in contact shares: their materials' constants, the effective radius R*
// (1/R* = sum 1/R) and mass m* (1/m* = sum 1/m; a wall has R = m = infinite).
struct PairConstants : MaterialPair {
  double effective_radius_m;  // R*
  double effective_mass_kg;   // m*
};

// Two values in series, 1/x = 1/a + 1/b, as a b / (a + b): R* and m* of two spheres. On any
// number type the contact law runs on (lanes.hpp).
template <class T>
inline T in_series(const T& a, const T& b) {
  return a * b / (a + b);
}

// Two spheres (finite radii and masses). Inline: the force loop calls it for every contact.
inline PairConstants pair_constants(const MaterialPair& m, double radius_a_m, double mass_a_kg,
                                    double radius_b_m, double mass_b_kg) {
  return {m, in_series(radius_a_m, radius_b_m), in_series(mass_a_kg, mass_b_kg)};
}

// A sphere on a wall, a body of infinite radius and mass: R* = R, m* = m.
inline PairConstants wall_constants(const MaterialPair& m, double radius_m, double mass_kg) {
  return {m, radius_m, mass_kg};
}

// The duration of a head-on Hertz impact without damping at approach speed v:
// 2.87 (m*^2 / (R* E*^2 v))^(1/5) (Johnson 1985, with E* as defined above).
double hertz_contact_duration_s(const PairConstants& pair, double approach_speed_m_s);

// Peak overlap of that impact: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
double hertz_peak_overlap_m(const PairConstants& pair, double approach_speed_m_s);

// The Rayleigh time step of a sphere, pi R sqrt(rho / G) / (0.1631 nu + 0.8766), the usual
// bound for Hertzian DEM (a fraction of it, the safety factor, is the time step).
double rayleigh_time_step_s(const Material& material, double radius_m, double density_kg_m3);

}  // namespace suffusion::dem
