// XDMF output of a consolidating column, read back independently by Python (xml.etree and
// h5py): two times in a temporal collection, every DataItem naming an HDF5 dataset of the
// stated dimensions, the displacement and pore pressure equal to the model's, the pressure at
// a mid-side node the mean of its side's corners; no partial XML left behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "python_check.hpp"
#include "suffusion/fem/poroelastic_model.hpp"
#include "suffusion/fem/xdmf_output.hpp"
#include "temp_dir.hpp"

namespace suffusion::fem {
namespace {

std::vector<NodeField> fields_of(const PoroelasticModel& model) {
  const Mesh& mesh = model.mesh();
  const std::vector<bool> corner = mesh.corner_nodes();
  NodeField u{"displacement", 2, {}}, p{"pore_pressure", 1, std::vector<double>(mesh.node_count(), 0.0)};
  for (int n = 0; n < static_cast<int>(mesh.node_count()); ++n) {
    u.values.insert(u.values.end(), {model.displacement_m(n, 0), model.displacement_m(n, 1)});
    if (corner[static_cast<std::size_t>(n)]) p.values[static_cast<std::size_t>(n)] = model.pressure_Pa(n);
  }
  p.values = complete_at_mid_side_nodes(mesh, p.values);
  return {u, p};
}

TEST(FemXdmf, TwoTimesReadBackByPythonAsWritten) {
  testing::TempDir dir;
  RectangleMeshSpec spec;
  spec.height_m = 4.0;
  spec.ny = 4;
  PoroelasticModel model(rectangle_mesh(spec), PoroelasticMaterial{});
  model.fix_displacement("left", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 1);
  model.add_traction("top", {0.0, -10e3});
  model.step(0.0);
  model.fix_pressure("top");
  XdmfWriter out(dir / "column", model.mesh());
  out.write(0.0, fields_of(model));
  model.step(3600.0);
  const std::vector<NodeField> later = fields_of(model);
  out.write(3600.0, later);
  EXPECT_FALSE(std::filesystem::exists(out.xdmf_file().string() + ".part"));

  ASSERT_TRUE(testing::python_imports("h5py", "python3-h5py"));
  const auto script = dir / "check.py";
  std::ofstream(script) << "import sys, h5py, xml.etree.ElementTree as ET\n"
                           "root = ET.parse(sys.argv[1]).getroot()\n"
                           "grids = root.findall('./Domain/Grid/Grid')\n"
                           "print('times', ' '.join(g.find('Time').get('Value') for g in grids))\n"
                           "f = h5py.File(sys.argv[2], 'r')\n"
                           "for item in root.iter('DataItem'):\n"
                           "    path = item.text.split(':')[1]\n"
                           "    dims = tuple(int(d) for d in item.get('Dimensions').split())\n"
                           "    assert f[path].shape == dims, (path, f[path].shape, dims)\n"
                           "last = grids[-1]\n"
                           "for a in last.findall('Attribute'):\n"
                           "    data = f[a.find('DataItem').text.split(':')[1]][()].ravel()\n"
                           "    print(a.get('Name'), ' '.join(repr(float(v)) for v in data))\n";
  const std::string command = std::string(testing::python) + " " + script.string() + " " + out.xdmf_file().string() + " " +
                              out.hdf5_file().string() + " > " + (dir / "parsed.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream parsed(dir / "parsed.txt");
  std::string line;
  std::getline(parsed, line);
  EXPECT_EQ(line, "times 0 3600");
  for (const NodeField& field : later) {
    ASSERT_TRUE(std::getline(parsed, line));
    std::istringstream values(line);
    std::string name;
    values >> name;
    EXPECT_EQ(name, field.name);
    for (const double expected : field.values) {
      double v;
      ASSERT_TRUE(values >> v) << name;
      EXPECT_EQ(v, expected) << name;
    }
  }
  // A mid-side node of the bottom element: the mean of its side's corners.
  const auto& element = model.mesh().elements[0];
  EXPECT_EQ(later[1].values[static_cast<std::size_t>(element[5])],
            0.5 * (model.pressure_Pa(element[1]) + model.pressure_Pa(element[2])));
}

}  // namespace
}  // namespace suffusion::fem
