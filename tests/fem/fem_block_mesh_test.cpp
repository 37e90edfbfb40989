// Block meshes: two blocks sharing a side make the same mesh as one rectangle (nodes merged,
// groups named), and the dam half model of thesis §7.4 has the area of its outline, its named
// points where the geometry puts them and its slope nodes on the slope.
#include <gtest/gtest.h>

#include <cmath>

#include "suffusion/fem/block_mesh.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {
namespace {

double area_m2(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& element : mesh.elements) {
    NodeCoordinates x;
    for (std::size_t a = 0; a < 8; ++a) x.col(static_cast<Eigen::Index>(a)) = mesh.nodes_m[static_cast<std::size_t>(element[a])];
    for (const QuadraturePoint& q : gauss_square(3)) {
      area += q.weight * jacobian_determinant(x, q.xi);
    }
  }
  return area;
}

TEST(FemBlockMesh, TwoBlocksSharingASideMakeOneRectangle) {
  using V = Eigen::Vector2d;
  const Mesh two = block_mesh({{{V(0, 0), V(1, 0), V(1, 1), V(0, 1)}, 2, 3, {"bottom", "", "top", "left"}},
                               {{V(1, 0), V(3, 0), V(3, 1), V(1, 1)}, 4, 3, {"bottom", "right", "top", ""}}});
  RectangleMeshSpec spec;
  spec.width_m = 3.0;
  spec.nx = 6;
  spec.ny = 3;
  const Mesh one = rectangle_mesh(spec);
  EXPECT_EQ(two.node_count(), one.node_count());
  EXPECT_EQ(two.element_count(), one.element_count());
  EXPECT_EQ(two.edge_group("bottom").size(), 6u);
  EXPECT_EQ(two.node_group("bottom").size(), one.node_group("bottom").size());
  EXPECT_EQ(two.node_group("left").size(), one.node_group("left").size());
  EXPECT_NEAR(area_m2(two), 3.0, 1e-12);
}

TEST(FemBlockMesh, DamHalfModelHasItsOutlineAndNamedPoints) {
  const DamMeshSpec spec;
  const Mesh mesh = dam_mesh(spec);
  const double toe = spec.crest_half_width_m + spec.slope_run_per_rise * spec.dam_height_m;
  const double outline = spec.length_m * spec.foundation_height_m +
                         0.5 * (spec.crest_half_width_m + toe) * spec.dam_height_m;
  EXPECT_NEAR(area_m2(mesh), outline, 1e-9 * outline);
  const auto at = [&](const char* group) { return mesh.nodes_m[static_cast<std::size_t>(mesh.node_group(group).at(0))]; };
  EXPECT_EQ(at("slope crest"), Eigen::Vector2d(spec.crest_half_width_m, spec.foundation_height_m + spec.dam_height_m));
  EXPECT_EQ(at("slope toe"), Eigen::Vector2d(toe, spec.foundation_height_m));
  EXPECT_NEAR(at("seepage point").x(), spec.seepage_point_x_m, 0.5 * spec.element_size_m);
  EXPECT_EQ(at("seepage point").y(), 0.0);
  for (const int n : mesh.node_group("slope")) {
    const Eigen::Vector2d x = mesh.nodes_m[static_cast<std::size_t>(n)];
    EXPECT_NEAR(x.y(), spec.foundation_height_m + (toe - x.x()) / spec.slope_run_per_rise, 1e-9) << "node " << n;
  }
  for (const int n : mesh.node_group("symmetry")) EXPECT_EQ(mesh.nodes_m[static_cast<std::size_t>(n)].x(), 0.0);
  EXPECT_FALSE(mesh.edge_group("ground").empty());
  EXPECT_THROW(dam_mesh({.length_m = 10.0}), std::invalid_argument);  // the toe would lie outside
}

}  // namespace
}  // namespace suffusion::fem
