// The dam-on-foundation half model of thesis §7.4 (Fig 7.2) as a `fem` scene describes it
// (suffusion/fem/fem_scene.hpp): its material, its mesh with the seepage point, its
// constraints, loads and geostatic state, its head history, and the places its series watch.
#pragma once

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <vector>

#include "suffusion/fem/fem_scene.hpp"
#include "suffusion/fem/block_mesh.hpp"
#include "suffusion/fem/erosion_model.hpp"

namespace suffusion::fem {

// A scene the dam cannot be built from (a fault the user can fix in the scene file).
struct DamSceneError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

ErosionMaterial dam_material(const FemScene& scene);
DamMeshSpec dam_outline(const FemScene& scene);

// The dam mesh with the seepage point's groups "seepage": the bottom nodes (and the sides
// between them) with x <= seepage.width. Throws DamSceneError when no side is that narrow.
Mesh dam_model_mesh(const FemScene& scene);

// The constraints and loads of the dam on a model of dam_model_mesh(): fixed and impermeable
// symmetry plane (rollers), bottom and right side; drained surface; the seepage point's head
// and fines outflow; buoyant weight with its K_0 geostatic stress; the skeleton of the scene.
void set_up_dam(const FemScene& scene, ErosionModel& model);

// The excess pore pressure of the seepage point at time t_s: the scene's head history.
double seepage_pressure_Pa(const FemScene& scene, const ErosionMaterial& material, double t_s);

// The places the run's summaries describe (thesis Fig 7.5): their mesh groups and keys.
inline constexpr const char* outline_points[] = {"slope crest", "slope toe", "seepage point"};
inline constexpr const char* outline_keys[] = {"slope_crest", "slope_toe", "seepage_point"};
inline constexpr std::size_t outline_count = std::size(outline_points);
inline constexpr std::size_t seepage_point = 2;  // of outline_points

// The node nearest to x (among the corner nodes only, or all).
int nearest_node(const Mesh& mesh, const Eigen::Vector2d& x, bool corners_only);
// The nodes of the scene's watched points; throws DamSceneError for a point outside the mesh.
std::vector<int> watched_nodes(const FemScene& scene, const Mesh& mesh);

// An element with a node as a corner, and the corner's reference point.
struct NodeSite {
  int element;
  Eigen::Vector2d xi;
};
// Per node, its site (element -1 for mid-side nodes).
std::vector<NodeSite> corner_sites(const Mesh& mesh);

// The corner node nearest to `node` (the fines content lives on corners).
int nearest_corner(const Mesh& mesh, int node);

// A Gauss point (element, reference coordinates) and the area it stands for (its weight times
// det J in the reference mesh).
struct SoilPoint {
  int element;
  Eigen::Vector2d xi;
  double area_m2;
};
// The Gauss points within radius_m of x, or the nearest one if none is.
std::vector<SoilPoint> soil_near(const Mesh& mesh, const Eigen::Vector2d& x, double radius_m);

}  // namespace suffusion::fem
