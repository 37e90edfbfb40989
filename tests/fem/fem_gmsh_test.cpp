// The gmsh MSH 4.1 reader on a two-element mesh written here: nodes, elements in gmsh's (our)
// order, physical surfaces and curves as node and edge groups; and each fault named with its
// line: another version, a binary file, a 6-node triangle, a missing node, an inverted element,
// a boundary line on no element side.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "suffusion/fem/gmsh_reader.hpp"

namespace suffusion::fem {
namespace {

// [0, 2] x [0, 1] as two 8-node quadrangles; "bottom" and "left" curves, "soil" surface.
std::string two_quads(const std::string& quad_a = "4 1 2 5 6 7 11 12 13", const std::string& version = "4.1 0 8",
                      const std::string& surface_type = "16") {
  return "$MeshFormat\n" + version + "\n$EndMeshFormat\n"
         "$PhysicalNames\n3\n1 101 \"bottom\"\n1 102 \"left\"\n2 201 \"soil\"\n$EndPhysicalNames\n"
         "$Entities\n0 2 1 0\n1 0 0 0 2 0 0 1 101 0\n2 0 0 0 0 1 0 1 102 0\n1 0 0 0 2 1 0 1 201 0\n$EndEntities\n"
         "$Nodes\n1 13 1 13\n2 1 0 13\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n13\n"
         "0 0 0\n1 0 0\n2 0 0\n2 1 0\n1 1 0\n0 1 0\n0.5 0 0\n1.5 0 0\n2 0.5 0\n1.5 1 0\n1 0.5 0\n0.5 1 0\n0 0.5 0\n"
         "$EndNodes\n"
         "$Elements\n3 5 1 5\n1 1 8 2\n1 1 2 7\n2 2 3 8\n1 2 8 1\n3 6 1 13\n2 1 " + surface_type + " 2\n" + quad_a +
         "\n5 2 3 4 5 8 9 10 11\n$EndElements\n";
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    read_gmsh(in, "mesh.msh");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(FemGmsh, ReadsNodesElementsAndPhysicalGroups) {
  std::istringstream in(two_quads());
  const Mesh mesh = read_gmsh(in, "mesh.msh");
  ASSERT_EQ(mesh.node_count(), 13u);
  ASSERT_EQ(mesh.element_count(), 2u);
  EXPECT_EQ(mesh.nodes_m[10], Eigen::Vector2d(1.0, 0.5));
  const std::array<int, 8> first{0, 1, 4, 5, 6, 10, 11, 12};  // gmsh tags less one
  EXPECT_EQ(mesh.elements[0], first);
  EXPECT_EQ(mesh.node_group("soil").size(), 13u);
  EXPECT_EQ(mesh.node_group("bottom"), (std::vector<int>{0, 1, 2, 6, 7}));
  EXPECT_EQ(mesh.node_group("left"), (std::vector<int>{0, 5, 12}));
  ASSERT_EQ(mesh.edge_group("bottom").size(), 2u);
  EXPECT_EQ(mesh.edge_group("bottom")[0].element, 0);
  EXPECT_EQ(mesh.edge_group("bottom")[0].side, 0);
  EXPECT_EQ(mesh.edge_group("bottom")[1].element, 1);
  ASSERT_EQ(mesh.edge_group("left").size(), 1u);
  EXPECT_EQ(mesh.edge_group("left")[0].side, 3);
  EXPECT_THROW(mesh.edge_group("soil"), std::invalid_argument);  // a surface has no edges
}

TEST(FemGmsh, EachFaultIsNamedWithItsLine) {
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  std::string m = error_of(two_quads("4 1 2 5 6 7 11 12 13", "2.2 0 8"));
  EXPECT_TRUE(has(m, "mesh.msh:2: MSH version 2.2")) << m;
  m = error_of(two_quads("4 1 2 5 6 7 11 12 13", "4.1 1 8"));
  EXPECT_TRUE(has(m, "binary")) << m;
  m = error_of(two_quads("4 1 2 5 6 7 11 12 13", "4.1 0 8", "9"));
  EXPECT_TRUE(has(m, "element type 9") && has(m, "accepted: 16")) << m;
  m = error_of(two_quads("4 1 2 5 6 7 11 12 99"));
  EXPECT_TRUE(has(m, "element 4 names node 99")) << m;
  m = error_of(two_quads("4 1 6 5 2 13 12 11 7"));  // clockwise
  EXPECT_TRUE(has(m, "element 0 is inverted")) << m;
  std::string off_side = two_quads();
  off_side.replace(off_side.find("2 2 3 8"), 7, "2 1 4 8");
  m = error_of(off_side);
  EXPECT_TRUE(has(m, "a line of physical group 'bottom' lies on no element side")) << m;
  m = error_of("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  EXPECT_TRUE(has(m, "no 8-node quadrangles")) << m;
  m = error_of("hello\n");
  EXPECT_TRUE(has(m, "not a gmsh MSH file")) << m;
}

}  // namespace
}  // namespace suffusion::fem
