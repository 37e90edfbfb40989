// Meshes from gmsh: the MSH 4.1 ASCII format (gmsh -format msh41), second-order serendipity
// quadrilaterals (gmsh element type 16, `Mesh.SecondOrderIncomplete = 1`), their node order
// being ours (corners counter-clockwise, then the mid-side nodes of sides 0-1, 1-2, 2-3, 3-0).
// Named physical groups become groups of the mesh: a physical surface gives a node group of
// its elements' nodes; a physical curve of 3-node lines (type 8) gives a node group and an
// edge group (the element sides the lines lie on). Other element types of dimension 0 or 1
// carry groups only; any other surface or volume element is refused. Every fault names the
// file and line, and the result passes check_mesh().
#pragma once

#include <filesystem>
#include <istream>
#include <string>

#include "suffusion/fem/mesh.hpp"

namespace suffusion::fem {

Mesh read_gmsh(const std::filesystem::path& file);
// The same from a stream; `source` names it in the messages.
Mesh read_gmsh(std::istream& in, const std::string& source);

}  // namespace suffusion::fem
