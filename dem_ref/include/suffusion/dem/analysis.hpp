// Analysis of a DEM state (thesis §§3.3.2, 3.4, 4.3.4): coordination numbers, the
// connectivity of the fines, contact and force fabric, strong force chains, void ratios by
// layer and the average stress from the contacts. Pure functions of the spheres, the contact
// list (DemSystem::contact_list(), suffusion/dem/contact_list.hpp) and a box or volume. SI
// units; angles in degrees where the name says so. Only sphere-sphere contacts count for the
// coordination numbers, the connectivity, the fabric and the force chains; the stress also
// takes the sphere-wall contacts. docs/dem.md, "Analysis", has the conventions at length.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "suffusion/dem/contact_list.hpp"
#include "suffusion/dem/particles.hpp"
#include "suffusion/dem/walls.hpp"

namespace suffusion::dem {

enum class ContactType : std::uint8_t { coarse_coarse = 0, coarse_fine = 1, fine_fine = 2 };
ContactType contact_type(const Particles& particles, const SphereContact& contact);

// Number of sphere-sphere contacts of each sphere.
std::vector<std::size_t> contacts_per_sphere(const Particles& particles, const std::vector<SphereContact>& contacts);

// Coordination number Z = 2 C / N (thesis Eq 3.6), C the contacts, N the spheres. By contact
// type (thesis Fig 3.21: Z_c-c, Z_c-f, Z_f-f) each is normalised by the same N of all spheres:
// Z_type = 2 C_type / N, so that Z = Z_c-c + Z_c-f + Z_f-f. With exclude_rattlers, the spheres
// with fewer than 2 contacts are left out and so are the contacts they take part in: N and C
// count only the others and the contacts between them (one pass, not repeated until none is
// left; not Thornton's (2C - N_1)/(N - N_0 - N_1), which keeps the contacts with rattlers).
struct CoordinationNumber {
  double total = 0.0;
  double coarse_coarse = 0.0;
  double coarse_fine = 0.0;
  double fine_fine = 0.0;
  std::size_t spheres = 0;   // N counted
  std::size_t contacts = 0;  // C counted
};
CoordinationNumber coordination_number(const Particles& particles, const std::vector<SphereContact>& contacts,
                                       bool exclude_rattlers = false);

// Connectivity of the fines (thesis Fig 3.20): element k is the number of fine grains with k
// sphere-sphere contacts, k = 0 .. the largest (empty without fines).
std::vector<std::size_t> fines_connectivity(const Particles& particles, const std::vector<SphereContact>& contacts);

// Anisotropy of a distribution of contact normals in the y-z plane, thesis Eqs 3.2-3.4:
//   E(phi) = 1/(2 pi) [1 + alpha cos 2(phi - beta)],
//   alpha = 2 sqrt(a^2 + b^2),  beta = 1/2 atan2(b, a),
//   a = integral E cos 2 phi,  b = integral E sin 2 phi.
// phi is the angle of the contact normal's projection onto the y-z plane, measured from +z
// towards +y; a normal and its opposite give the same 2 phi, so the sign of n does not matter.
// Each contact counts with the weight w |n_yz|^2, |n_yz|^2 = n_y^2 + n_z^2 (a normal along x
// has no angle in that plane and no weight), so that the integrals are
//   a = sum w (n_z^2 - n_y^2) / sum w |n_yz|^2,   b = sum w 2 n_y n_z / sum w |n_yz|^2,
// a and b of the 2-D fabric tensor of the projected normals. w = 1 for the contact normals
// (alpha_c), w = |F_n| for the normal forces (alpha_n: the distribution of the normal force
// over directions, thesis Fig 3.17). beta in degrees, in [0, 180): 0 is along z (the
// vertical, the loading and flow axis), 90 along y (the thesis' 1.51 deg for triaxial
// compression and 90.8 deg for extension read so). All normals along z: alpha = 2 (a
// delta at phi = 0, for which the truncated series of Eq 3.2 is negative elsewhere), beta =
// 0; an isotropic 3-D distribution: alpha = 0. alpha = beta = 0 when no contact has a y-z
// component.
struct PlaneAnisotropy {
  double alpha = 0.0;
  double beta_deg = 0.0;
};

// The 3-D fabric tensor Phi = sum w n (x) n / sum w (trace 1; I/3 when isotropic) and its
// deviatoric invariant sqrt(3/2 Phi' : Phi'), Phi' = Phi - I/3, which is 0 when isotropic and
// 1 when all normals are parallel (for an axisymmetric Phi it is Phi_axial - Phi_radial), with
// the y-z plane anisotropy of the same weights.
struct Fabric {
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  double deviatoric_invariant = 0.0;
  PlaneAnisotropy plane;
};
// w = 1.
Fabric contact_fabric(const std::vector<SphereContact>& contacts);
// w = |F_n|.
Fabric normal_force_fabric(const std::vector<SphereContact>& contacts);

// Strong force chains (thesis §3.4.4, §4.3.6): the contacts with F_n > factor <F_n>, <F_n> the
// mean normal force of all sphere-sphere contacts (factor 1.2 in the thesis), counted by type.
struct StrongChains {
  double mean_normal_force_N = 0.0;
  double threshold_N = 0.0;
  std::size_t contacts = 0;  // all sphere-sphere contacts
  std::size_t strong = 0;
  std::size_t coarse_coarse = 0;
  std::size_t coarse_fine = 0;
  std::size_t fine_fine = 0;
};
StrongChains strong_force_chains(const Particles& particles, const std::vector<SphereContact>& contacts,
                                 double factor = 1.2);

// Void ratio and the intergranular and inter-fine void ratios of a volume V holding the solid
// volumes V_s^c (coarse) and V_s^f (fine), thesis Eqs 4.1-4.3:
//   e = V_v / V_s,  V_v = V - V_s, V_s = V_s^c + V_s^f,
//   e_c = (V_v + V_s^f) / V_s^c = (e + f_c) / (1 - f_c),
//   e_f = V_v / V_s^f = e / f_c,
// with f_c = V_s^f / V_s the fines content by solid volume (by mass for equal densities).
// e_f is infinite without fines, e_c without coarse grains.
struct VoidRatios {
  double e = 0.0;
  double e_c = 0.0;
  double e_f = 0.0;
  double fines_content = 0.0;  // f_c
};
VoidRatios void_ratios(double volume_m3, double solid_coarse_m3, double solid_fine_m3);

// The volume of a sphere (radius r, centre at c along an axis) between the planes lower and
// upper of that axis: pi [r^2 t - t^3/3] from t = clamp(lower - c) to clamp(upper - c), t
// clamped to [-r, r] (the difference of two spherical caps, exact).
double sphere_slab_volume_m3(double radius_m, double centre_m, double lower_m, double upper_m);

// A box [lower, upper] cut into `layers` equal layers across `axis` (thesis Fig 3.10: 4
// layers along z, the flow axis). periodic_along_axis: the box is periodic along that axis,
// and a sphere sticking out of one end counts in the layer at the other end too.
struct LayerBox {
  Eigen::Vector3d lower_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_m = Eigen::Vector3d::Zero();
  int axis = 2;
  int layers = 4;
  bool periodic_along_axis = false;
};
struct Layer {
  double lower_m = 0.0;  // its bounds along the axis
  double upper_m = 0.0;
  double volume_m3 = 0.0;
  double solid_coarse_m3 = 0.0;
  double solid_fine_m3 = 0.0;
  VoidRatios ratios;
};
// The solid volume of each layer is that of the spheres' parts between its planes, exactly
// (sphere_slab_volume_m3), not counted by centres; across the axis every sphere counts whole
// (the lateral faces are walls or periodic boundaries), so the layers' solid volumes sum to the
// spheres' volume when no sphere sticks out of the box's ends. Throws std::invalid_argument
// for an empty box, an axis outside 0-2 or layers < 1.
std::vector<Layer> layer_void_ratios(const Particles& particles, const LayerBox& box);

// The average stress of the contacts in a volume V (Love-Weber):
//   sigma_ab = 1/V sum_c f_a l_b,
// over the sphere-sphere contacts (f the force on i, l = x_i - x_j) and the sphere-wall
// contacts (f the force on the sphere, l = x_sphere - contact point). Compression positive:
// two spheres pressed together have f and l both along n, f (x) l = F_n |l| n (x) n > 0. With
// the wall contacts the sum is exact in static equilibrium: it then equals 1/V sum x (x) t of
// the wall tractions, for a cuboid of walls the wall force over the area on the diagonal
// (cuboid_stress_Pa() of cuboid_sample.hpp). V is the box's volume (between the walls, or the periodic cell).
Eigen::Matrix3d contact_stress_Pa(const ContactList& contacts, double volume_m3);


}  // namespace suffusion::dem
