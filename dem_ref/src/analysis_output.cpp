#include "suffusion/dem/analysis_output.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "suffusion/dem/analysis.hpp"
#include "suffusion/dem/cuboid_sample.hpp"

namespace suffusion::dem {

namespace {

// The layers of the sample between its walls: 4 along z (thesis Fig 3.10).
std::vector<Layer> sample_layers(const DemSystem& system) {
  LayerBox box;
  box.lower_m = cuboid_lower_m(system.walls());
  box.upper_m = box.lower_m + cuboid_size_m(system.walls());
  return layer_void_ratios(system.particles(), box);
}

}  // namespace

std::vector<double> microstructure(const DemSystem& system) {
  const Particles& p = system.particles();
  const ContactList contacts = system.contact_list();
  const CoordinationNumber z = coordination_number(p, contacts.spheres, false);
  const Fabric normals = contact_fabric(contacts.spheres);
  const Fabric forces = normal_force_fabric(contacts.spheres);
  double force[3] = {0.0, 0.0, 0.0}, count[3] = {0.0, 0.0, 0.0};
  for (const SphereContact& c : contacts.spheres) {
    const auto type = static_cast<std::size_t>(contact_type(p, c));
    force[type] += c.normal_force_N;
    count[type] += 1.0;
  }
  const auto mean = [&](std::size_t type) { return count[type] > 0.0 ? force[type] / count[type] : NAN; };
  std::vector<double> columns{z.coarse_coarse, z.coarse_fine, z.fine_fine, normals.plane.alpha, forces.plane.alpha,
                              forces.plane.beta_deg, mean(1), mean(2)};
  const std::vector<Layer> layers = sample_layers(system);
  double volume = 0.0, coarse = 0.0, fine = 0.0;
  for (const Layer& layer : layers) {
    volume += layer.volume_m3;
    coarse += layer.solid_coarse_m3;
    fine += layer.solid_fine_m3;
  }
  const VoidRatios whole = void_ratios(volume, coarse, fine);
  columns.push_back(whole.e_c);
  columns.push_back(whole.e_f);
  for (const Layer& layer : layers) columns.push_back(layer.ratios.e);
  return columns;
}

void write_analysis(RunWriter& writer, const std::string& prefix, const DemSystem& system) {
  const Particles& p = system.particles();
  const ContactList contacts = system.contact_list();
  const Eigen::Vector3d size = cuboid_size_m(system.walls());
  const Eigen::Vector3d walls = cuboid_stress_Pa(system.walls());
  const Eigen::Matrix3d stress = contact_stress_Pa(contacts, size.prod());
  auto put = [&](const std::string& name, double value, const char* units, const std::string& what) {
    writer.write_summary(prefix + name, value, units, what);
  };
  using std::numbers::pi;
  double coarse = 0.0, fine = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    (p.grain[i] == Grain::fine ? fine : coarse) += 4.0 / 3.0 * pi * std::pow(p.radius_m[i], 3);
  }
  const VoidRatios e = void_ratios(size.prod(), coarse, fine);
  put("grains", static_cast<double>(p.size()), "-", "spheres in the sample");
  put("fines_content", e.fines_content, "-", "fines share of the solid volume (= by mass)");
  put("void_ratio", e.e, "-", "e (thesis Eq 4.1)");
  put("intergranular_void_ratio", e.e_c, "-", "e_c (thesis Eq 4.2)");
  put("interfine_void_ratio", e.e_f, "-", "e_f (thesis Eq 4.3)");
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, static_cast<char>('x' + a));
    put("size_" + axis, size[a], "m", "sample size between the walls along " + axis);
    put("wall_stress_" + axis, walls[a], "Pa", "normal stress from the " + axis + " walls");
    put("contact_stress_" + axis + axis, stress(a, a), "Pa",
        "Love-Weber stress of the contacts (with the wall contacts), " + axis + axis);
  }
  const CoordinationNumber z = coordination_number(p, contacts.spheres, false);
  put("coordination_number", z.total, "-", "Z = 2C/N (thesis Eq 3.6)");
  put("coordination_cc", z.coarse_coarse, "-", "2 C_cc / N");
  put("coordination_cf", z.coarse_fine, "-", "2 C_cf / N");
  put("coordination_ff", z.fine_fine, "-", "2 C_ff / N");
  put("mechanical_coordination_number", coordination_number(p, contacts.spheres, true).total, "-",
      "Z without rattlers (spheres with fewer than 2 contacts)");
  const std::vector<std::size_t> connectivity = fines_connectivity(p, contacts.spheres);
  for (std::size_t k = 0; k < connectivity.size(); ++k) {
    put("fines_with_" + std::to_string(k) + "_contacts", static_cast<double>(connectivity[k]), "-",
        "fine grains with " + std::to_string(k) + " contacts (connectivity, thesis Fig 3.20)");
  }
  const Fabric normals = contact_fabric(contacts.spheres);
  const Fabric forces = normal_force_fabric(contacts.spheres);
  put("contact_anisotropy_alpha", normals.plane.alpha, "-", "alpha_c of the contact normals (thesis Eq 3.3)");
  put("contact_anisotropy_beta", normals.plane.beta_deg, "deg", "beta_c, 0 along z (thesis Eq 3.4)");
  put("force_anisotropy_alpha", forces.plane.alpha, "-", "alpha_n of the normal forces (thesis Eq 3.3)");
  put("force_anisotropy_beta", forces.plane.beta_deg, "deg", "beta_n, 0 along z (thesis Eq 3.4)");
  put("fabric_deviator", normals.deviatoric_invariant, "-", "sqrt(3/2 Phi':Phi') of the contact fabric tensor");
  const StrongChains chains = strong_force_chains(p, contacts.spheres, 1.2);
  const double all = std::max<double>(1.0, static_cast<double>(chains.contacts));
  put("strong_chain_fraction", static_cast<double>(chains.strong) / all, "-",
      "contacts with F_n > 1.2 <F_n> (thesis §3.4.4)");
  put("strong_chains_cc", static_cast<double>(chains.coarse_coarse) / all, "-", "... of them c-c, share of all");
  put("strong_chains_cf", static_cast<double>(chains.coarse_fine) / all, "-", "... c-f");
  put("strong_chains_ff", static_cast<double>(chains.fine_fine) / all, "-", "... f-f");
  const std::vector<Layer> layers = sample_layers(system);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    put("layer_void_ratio_" + std::to_string(k + 1), layers[k].ratios.e, "-",
        "e of layer " + std::to_string(k + 1) + " of 4 along z, from the bottom (thesis Fig 3.10)");
    double fines = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double z_m = p.position_m[i].z();
      if (p.grain[i] == Grain::fine && z_m >= layers[k].lower_m && z_m < layers[k].upper_m) fines += 1.0;
    }
    put("fines_in_layer_" + std::to_string(k + 1), fines, "-",
        "fine grains with their centre in layer " + std::to_string(k + 1) + " along the flow axis");
  }
}

}  // namespace suffusion::dem
