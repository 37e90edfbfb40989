#include "suffusion/fem/dam_scene.hpp"

#include <cmath>

#include "suffusion/common/format.hpp"
#include "suffusion/fem/assembly.hpp"
#include "suffusion/fem/element_geometry.hpp"

namespace suffusion::fem {

ErosionMaterial dam_material(const FemScene& s) {
  ErosionMaterial m;
  // Designated initialisers: a reordered member fails to compile instead of taking another's value.
  m.skeleton = {.young_modulus_Pa = s.young_modulus_Pa, .poisson_ratio = s.poisson_ratio};
  m.permeability = scene_permeability(s);
  m.erosion = scene_erosion_law(s);
  m.initial_porosity = s.initial_porosity;
  m.initial_fines_content = s.initial_fines_content;
  m.solid_density_kg_m3 = s.solid_density_kg_m3;
  m.fluid_density_kg_m3 = s.fluid_density_kg_m3;
  m.fines_dispersion_m2_s = s.fines_dispersion_m2_s;
  m.dispersivity_m = s.dispersivity_m;
  return m;
}

DamMeshSpec dam_outline(const FemScene& s) {
  DamMeshSpec spec;
  spec.length_m = s.length_m;
  spec.foundation_height_m = s.foundation_height_m;
  spec.dam_height_m = s.dam_height_m;
  spec.crest_half_width_m = s.crest_half_width_m;
  spec.slope_run_per_rise = s.slope_run_per_rise;
  spec.seepage_point_x_m = 0.5 * s.seepage_width_m;
  spec.element_size_m = s.element_size_m;
  return spec;
}

Mesh dam_model_mesh(const FemScene& s) {
  Mesh mesh = dam_mesh(dam_outline(s));
  auto inside = [&](int node) { return mesh.nodes_m[static_cast<std::size_t>(node)].x() <= s.seepage_width_m + 1e-9; };
  std::vector<int>& nodes = mesh.node_groups["seepage"];
  for (const int n : mesh.node_group("bottom")) {
    if (inside(n)) nodes.push_back(n);
  }
  std::vector<Edge>& edges = mesh.edge_groups["seepage"];
  for (const Edge& e : mesh.edge_group("bottom")) {
    const std::array<int, 3> ends = mesh.edge_nodes(e);
    if (inside(ends[0]) && inside(ends[2])) edges.push_back(e);
  }
  if (edges.empty()) {
    throw DamSceneError("fem: seepage.width = " + format_number(s.seepage_width_m) +
                        " m is narrower than the bottom elements (mesh.element_size = " +
                        format_number(s.element_size_m) + " m); accepted at least one element side");
  }
  return mesh;
}

void set_up_dam(const FemScene& s, ErosionModel& model) {
  model.fix_displacement("symmetry", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 0);
  model.fix_displacement("bottom", 1);
  for (const char* surface : {"ground", "slope", "crest"}) model.fix_pressure(surface, 0.0);
  model.fix_pressure("seepage", seepage_pressure_Pa(s, model.material(), 0.0));
  const double gravity = model.material().gravity_m_s2;
  model.set_fines_outflow("seepage");
  if (s.suffusion_strains) model.enable_suffusion_strains(s.critical_state);
  // Excess pore pressure: the skeleton carries its buoyant weight.
  const double buoyant_weight = (1.0 - s.initial_porosity) * (s.solid_density_kg_m3 - s.fluid_density_kg_m3) * gravity;
  model.add_body_force([buoyant_weight](const Eigen::Vector2d&) { return Eigen::Vector2d(0.0, -buoyant_weight); });
  const double k0 = s.lateral_stress_ratio;
  const DamMeshSpec outline = dam_outline(s);
  model.set_initial_effective_stress([&outline, buoyant_weight, k0](const Eigen::Vector2d& x) {
    const double vertical = -buoyant_weight * (outline.surface_height_m(x.x()) - x.y());  // tension positive
    return InitialStress{Eigen::Vector3d(k0 * vertical, vertical, 0.0), k0 * vertical};
  });
  if (s.critical_state_skeleton) model.enable_critical_state_skeleton(s.critical_state);
}

double seepage_pressure_Pa(const FemScene& s, const ErosionMaterial& material, double t_s) {
  return -s.fluid_density_kg_m3 * material.gravity_m_s2 * s.head_drop_m.at(t_s);
}

int nearest_node(const Mesh& mesh, const Eigen::Vector2d& x, bool corners_only) {
  const std::vector<bool> corner = mesh.corner_nodes();
  int best = -1;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    if ((corner[n] || !corners_only) &&
        (best < 0 || (mesh.nodes_m[n] - x).squaredNorm() < (mesh.nodes_m[static_cast<std::size_t>(best)] - x).squaredNorm())) {
      best = static_cast<int>(n);
    }
  }
  return best;
}

std::vector<int> watched_nodes(const FemScene& s, const Mesh& mesh) {
  std::vector<int> nodes;
  for (const FemScene::WatchedPoint& p : s.watched) {
    const Eigen::Vector2d x(p.x_m, p.y_m);
    const int node = nearest_node(mesh, x, false);
    const double off_m = (mesh.nodes_m[static_cast<std::size_t>(node)] - x).norm();
    if (off_m > s.element_size_m) {
      throw DamSceneError("fem: watched point '" + p.name + "' at (" + format_number(p.x_m) + ", " + format_number(p.y_m) +
                          ") m is " + format_number(off_m) + " m from the nearest node of the dam; accepted: a point "
                          "in the dam or its foundation (within mesh.element_size of a node)");
    }
    nodes.push_back(node);
  }
  return nodes;
}

std::vector<NodeSite> corner_sites(const Mesh& mesh) {
  std::vector<NodeSite> sites(mesh.node_count(), NodeSite{-1, Eigen::Vector2d::Zero()});
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    for (std::size_t a = 0; a < 4; ++a) {
      NodeSite& site = sites[static_cast<std::size_t>(mesh.elements[e][a])];
      if (site.element < 0) site = {static_cast<int>(e), reference_nodes()[a]};
    }
  }
  return sites;
}

int nearest_corner(const Mesh& mesh, int node) {
  return nearest_node(mesh, mesh.nodes_m[static_cast<std::size_t>(node)], true);
}

std::vector<SoilPoint> soil_near(const Mesh& mesh, const Eigen::Vector2d& x, double radius_m) {
  const std::vector<QuadraturePoint>& points = gauss_square(3);
  std::vector<SoilPoint> near;
  SoilPoint nearest{-1, Eigen::Vector2d::Zero(), 0.0};
  double nearest_m = HUGE_VAL;
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const NodeCoordinates xe = element_coordinates(mesh, static_cast<int>(e));
    for (std::size_t g = 0; g < points.size(); ++g) {
      const double distance_m = (mapped_position(xe, points[g].xi) - x).norm();
      const SoilPoint p{static_cast<int>(e), points[g].xi, points[g].weight * point_geometry(xe, points[g].xi).det_J};
      if (distance_m <= radius_m) near.push_back(p);
      if (distance_m < nearest_m) {
        nearest_m = distance_m;
        nearest = p;
      }
    }
  }
  if (near.empty()) near.push_back(nearest);
  return near;
}

}  // namespace suffusion::fem
