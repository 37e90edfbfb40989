#include "suffusion/fem/xdmf_output.hpp"

#include <hdf5.h>

#include <fstream>
#include <stdexcept>

namespace suffusion::fem {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("XDMF output: HDF5 failed to " + what);
}

// A dataset of rows x columns doubles (or 64-bit integers) at `path`, its groups created.
void write_dataset(hid_t file, const std::string& path, const void* data, hid_t type, std::size_t rows,
                   std::size_t columns) {
  const hsize_t dims[2] = {rows, columns};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t set = H5Dcreate2(file, path.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(links);
  H5Sclose(space);
  if (set < 0) throw std::runtime_error("XDMF output: cannot create " + path);
  const herr_t status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  check(status, "write " + path);
}

template <class Write>
void with_file(const std::filesystem::path& h5, bool create, Write write) {
  const hid_t file = create ? H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                            : H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("XDMF output: cannot open " + h5.string());
  try {
    write(file);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  check(H5Fclose(file), "close " + h5.string());
}

}  // namespace

std::vector<double> complete_at_mid_side_nodes(const Mesh& mesh, std::vector<double> values) {
  for (const auto& element : mesh.elements) {
    for (std::size_t side = 0; side < 4; ++side) {
      values[static_cast<std::size_t>(element[side + 4])] =
          0.5 * (values[static_cast<std::size_t>(element[side])] + values[static_cast<std::size_t>(element[(side + 1) % 4])]);
    }
  }
  return values;
}

XdmfWriter::XdmfWriter(const std::filesystem::path& path, const Mesh& mesh)
    : xdmf_(std::filesystem::path(path).replace_extension(".xdmf")),
      h5_(std::filesystem::path(path).replace_extension(".h5")),
      nodes_(mesh.node_count()),
      elements_(mesh.element_count()) {
  std::vector<double> xy;
  for (const Eigen::Vector2d& x : mesh.nodes_m) xy.insert(xy.end(), {x.x(), x.y()});
  std::vector<long long> topology;
  for (const auto& element : mesh.elements) topology.insert(topology.end(), element.begin(), element.end());
  with_file(h5_, true, [&](hid_t file) {
    write_dataset(file, "/mesh/geometry", xy.data(), H5T_NATIVE_DOUBLE, nodes_, 2);
    write_dataset(file, "/mesh/topology", topology.data(), H5T_NATIVE_LLONG, elements_, 8);
  });
  write_xml();
}

void XdmfWriter::write(double time_s, const std::vector<NodeField>& fields) {
  Written written{time_s, {}};
  const std::string group = "/step" + std::to_string(times_.size());
  with_file(h5_, false, [&](hid_t file) {
    for (const NodeField& f : fields) {
      if ((f.components != 1 && f.components != 2) || f.values.size() != nodes_ * static_cast<std::size_t>(f.components)) {
        throw std::invalid_argument("XDMF output: field " + f.name + " has " + std::to_string(f.values.size()) +
                                    " values; accepted: 1 or 2 per node (" + std::to_string(nodes_) + " nodes)");
      }
      write_dataset(file, group + "/" + f.name, f.values.data(), H5T_NATIVE_DOUBLE, nodes_,
                    static_cast<std::size_t>(f.components));
      written.fields.emplace_back(f.name, f.components);
    }
  });
  times_.push_back(std::move(written));
  write_xml();
}

void XdmfWriter::write_xml() const {
  const std::string h5 = h5_.filename().string();
  const std::filesystem::path partial = xdmf_.string() + ".part";
  {
    std::ofstream xml(partial);
    xml << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      xml << "<Grid Name=\"step" << k << "\" GridType=\"Uniform\">\n<Time Value=\"" << times_[k].time_s << "\"/>\n"
          << "<Topology TopologyType=\"Quadrilateral_8\" NumberOfElements=\"" << elements_ << "\">\n"
          << "<DataItem Dimensions=\"" << elements_ << " 8\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5
          << ":/mesh/topology</DataItem>\n</Topology>\n<Geometry GeometryType=\"XY\">\n<DataItem Dimensions=\"" << nodes_
          << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/mesh/geometry</DataItem>\n</Geometry>\n";
      for (const auto& [name, components] : times_[k].fields) {
        xml << "<Attribute Name=\"" << name << "\" AttributeType=\"" << (components == 1 ? "Scalar" : "Vector")
            << "\" Center=\"Node\">\n<DataItem Dimensions=\"" << nodes_ << (components == 1 ? "" : " 2")
            << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/step" << k << "/" << name
            << "</DataItem>\n</Attribute>\n";
      }
      xml << "</Grid>\n";
    }
    xml << "</Grid>\n</Domain>\n</Xdmf>\n";
    if (!xml) throw std::runtime_error("XDMF output: cannot write " + partial.string());
  }
  std::filesystem::rename(partial, xdmf_);
}

}  // namespace suffusion::fem
