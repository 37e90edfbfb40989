#include "suffusion/dem/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace suffusion::dem {

namespace {

using std::numbers::pi;

std::size_t type_index(const Particles& p, const SphereContact& c) { return static_cast<std::size_t>(contact_type(p, c)); }

// Phi = sum w n n / sum w with its invariant, and the y-z plane anisotropy of Eqs 3.2-3.4.
template <typename Weight>
Fabric fabric(const std::vector<SphereContact>& contacts, Weight weight) {
  Fabric out;
  double total = 0.0, cos2 = 0.0, sin2 = 0.0, plane = 0.0;
  for (const SphereContact& c : contacts) {
    const double w = weight(c);
    const Eigen::Vector3d& n = c.normal;
    out.tensor += w * n * n.transpose();
    total += w;
    cos2 += w * (n.z() * n.z() - n.y() * n.y());
    sin2 += w * 2.0 * n.y() * n.z();
    plane += w * (n.y() * n.y() + n.z() * n.z());
  }
  if (total > 0.0) {
    out.tensor /= total;
    const Eigen::Matrix3d deviator = out.tensor - Eigen::Matrix3d::Identity() / 3.0;
    out.deviatoric_invariant = std::sqrt(1.5 * deviator.squaredNorm());
  }
  if (plane > 0.0) {
    const double a = cos2 / plane, b = sin2 / plane;
    out.plane.alpha = 2.0 * std::hypot(a, b);
    double beta = 0.5 * std::atan2(b, a) * 180.0 / pi;  // (-90, 90]
    if (beta < 0.0) beta += 180.0;
    out.plane.beta_deg = beta;
  }
  return out;
}

}  // namespace

ContactType contact_type(const Particles& p, const SphereContact& c) {
  const int fines = (p.grain[c.i] == Grain::fine ? 1 : 0) + (p.grain[c.j] == Grain::fine ? 1 : 0);
  return static_cast<ContactType>(fines);
}

std::vector<std::size_t> contacts_per_sphere(const Particles& p, const std::vector<SphereContact>& contacts) {
  std::vector<std::size_t> count(p.size(), 0);
  for (const SphereContact& c : contacts) {
    ++count[c.i];
    ++count[c.j];
  }
  return count;
}

CoordinationNumber coordination_number(const Particles& p, const std::vector<SphereContact>& contacts,
                                       bool exclude_rattlers) {
  const std::vector<std::size_t> count = contacts_per_sphere(p, contacts);
  const auto kept = [&](std::size_t i) { return !exclude_rattlers || count[i] >= 2; };
  CoordinationNumber out;
  for (std::size_t i = 0; i < p.size(); ++i) out.spheres += kept(i) ? 1 : 0;
  std::array<std::size_t, 3> by_type{};
  for (const SphereContact& c : contacts) {
    if (!kept(c.i) || !kept(c.j)) continue;
    ++out.contacts;
    ++by_type[type_index(p, c)];
  }
  if (out.spheres == 0) return out;
  const double n = static_cast<double>(out.spheres);
  out.total = 2.0 * static_cast<double>(out.contacts) / n;
  out.coarse_coarse = 2.0 * static_cast<double>(by_type[0]) / n;
  out.coarse_fine = 2.0 * static_cast<double>(by_type[1]) / n;
  out.fine_fine = 2.0 * static_cast<double>(by_type[2]) / n;
  return out;
}

std::vector<std::size_t> fines_connectivity(const Particles& p, const std::vector<SphereContact>& contacts) {
  const std::vector<std::size_t> count = contacts_per_sphere(p, contacts);
  std::vector<std::size_t> histogram;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.grain[i] != Grain::fine) continue;
    if (count[i] >= histogram.size()) histogram.resize(count[i] + 1, 0);
    ++histogram[count[i]];
  }
  return histogram;
}

Fabric contact_fabric(const std::vector<SphereContact>& contacts) {
  return fabric(contacts, [](const SphereContact&) { return 1.0; });
}

Fabric normal_force_fabric(const std::vector<SphereContact>& contacts) {
  return fabric(contacts, [](const SphereContact& c) { return std::fabs(c.normal_force_N); });
}

StrongChains strong_force_chains(const Particles& p, const std::vector<SphereContact>& contacts, double factor) {
  StrongChains out;
  out.contacts = contacts.size();
  if (contacts.empty()) return out;
  for (const SphereContact& c : contacts) out.mean_normal_force_N += c.normal_force_N;
  out.mean_normal_force_N /= static_cast<double>(contacts.size());
  out.threshold_N = factor * out.mean_normal_force_N;
  for (const SphereContact& c : contacts) {
    if (!(c.normal_force_N > out.threshold_N)) continue;
    ++out.strong;
    switch (contact_type(p, c)) {
      case ContactType::coarse_coarse: ++out.coarse_coarse; break;
      case ContactType::coarse_fine: ++out.coarse_fine; break;
      case ContactType::fine_fine: ++out.fine_fine; break;
    }
  }
  return out;
}

VoidRatios void_ratios(double volume_m3, double solid_coarse_m3, double solid_fine_m3) {
  VoidRatios out;
  const double solid = solid_coarse_m3 + solid_fine_m3;
  const double voids = volume_m3 - solid;
  const double inf = std::numeric_limits<double>::infinity();
  out.e = solid > 0.0 ? voids / solid : inf;
  out.fines_content = solid > 0.0 ? solid_fine_m3 / solid : 0.0;
  out.e_c = out.fines_content < 1.0 ? (out.e + out.fines_content) / (1.0 - out.fines_content) : inf;
  out.e_f = out.fines_content > 0.0 ? out.e / out.fines_content : inf;
  return out;
}

double sphere_slab_volume_m3(double r, double centre, double lower, double upper) {
  const double t0 = std::clamp(lower - centre, -r, r), t1 = std::clamp(upper - centre, -r, r);
  if (!(t1 > t0)) return 0.0;
  const auto primitive = [r](double t) { return r * r * t - t * t * t / 3.0; };
  return pi * (primitive(t1) - primitive(t0));
}

std::vector<Layer> layer_void_ratios(const Particles& p, const LayerBox& box) {
  if (box.axis < 0 || box.axis > 2) {
    throw std::invalid_argument("layer void ratios: axis " + std::to_string(box.axis) + " is not 0, 1 or 2");
  }
  if (box.layers < 1) {
    throw std::invalid_argument("layer void ratios: layers " + std::to_string(box.layers) + " must be >= 1");
  }
  if (!((box.upper_m - box.lower_m).minCoeff() > 0.0)) {
    throw std::invalid_argument("layer void ratios: the box is empty (upper must exceed lower on every axis)");
  }
  const auto a = static_cast<Eigen::Index>(box.axis);
  const double length = box.upper_m[a] - box.lower_m[a];
  const double thickness = length / box.layers;
  const double cross_section = (box.upper_m - box.lower_m).prod() / length;
  std::vector<Layer> layers(static_cast<std::size_t>(box.layers));
  for (std::size_t k = 0; k < layers.size(); ++k) {
    Layer& layer = layers[k];
    layer.lower_m = box.lower_m[a] + static_cast<double>(k) * thickness;
    layer.upper_m = k + 1 == layers.size() ? box.upper_m[a] : layer.lower_m + thickness;
    layer.volume_m3 = cross_section * (layer.upper_m - layer.lower_m);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = p.radius_m[i], x = p.position_m[i][a];
      double solid = sphere_slab_volume_m3(r, x, layer.lower_m, layer.upper_m);
      if (box.periodic_along_axis) {
        solid += sphere_slab_volume_m3(r, x - length, layer.lower_m, layer.upper_m) +
                 sphere_slab_volume_m3(r, x + length, layer.lower_m, layer.upper_m);
      }
      (p.grain[i] == Grain::fine ? layer.solid_fine_m3 : layer.solid_coarse_m3) += solid;
    }
    layer.ratios = void_ratios(layer.volume_m3, layer.solid_coarse_m3, layer.solid_fine_m3);
  }
  return layers;
}

Eigen::Matrix3d contact_stress_Pa(const ContactList& contacts, double volume_m3) {
  if (!(volume_m3 > 0.0)) {
    throw std::invalid_argument("contact stress: volume " + std::to_string(volume_m3) + " m^3 must be > 0");
  }
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const SphereContact& c : contacts.spheres) sum += c.force_N() * c.branch_m.transpose();
  for (const WallContact& c : contacts.walls) sum += c.force_N * c.branch_m.transpose();
  return sum / volume_m3;
}

}  // namespace suffusion::dem
