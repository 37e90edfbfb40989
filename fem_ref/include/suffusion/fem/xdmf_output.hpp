// Fields of a mesh over time as XDMF 3 (the XML ParaView opens) with the arrays in one HDF5
// file beside it: the mesh once (geometry XY, topology Quadrilateral_8 in our node order, which
// is XDMF's), then per output time the nodal fields. Pressure-like fields live on the corner
// nodes; at a mid-side node they are written as the mean of its side's corners (the bilinear
// field's value there), so every field is a node attribute.
//
// The XML is rewritten after each time, naming only what the HDF5 file already holds, so a
// killed run leaves a readable series of the times written so far.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "suffusion/fem/mesh.hpp"

namespace suffusion::fem {

struct NodeField {
  std::string name;
  int components = 1;          // 1 (scalar) or 2 (a vector in the plane)
  std::vector<double> values;  // node-major: components per node
};

class XdmfWriter {
 public:
  // Writes PATH.xdmf and PATH.h5 (the extension of `path` is replaced).
  XdmfWriter(const std::filesystem::path& path, const Mesh& mesh);
  void write(double time_s, const std::vector<NodeField>& fields);
  const std::filesystem::path& xdmf_file() const { return xdmf_; }
  const std::filesystem::path& hdf5_file() const { return h5_; }

 private:
  void write_xml() const;

  std::filesystem::path xdmf_, h5_;
  std::size_t nodes_, elements_;
  struct Written {
    double time_s;
    std::vector<std::pair<std::string, int>> fields;  // name, components
  };
  std::vector<Written> times_;
};

// A corner-node field (values at corner nodes, any value elsewhere) completed at the mid-side
// nodes by the mean of their side's corners.
std::vector<double> complete_at_mid_side_nodes(const Mesh& mesh, std::vector<double> corner_values);

}  // namespace suffusion::fem
