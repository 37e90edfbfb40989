// The packings of the DEM throughput benchmark as LAMMPS/LIGGGHTS data files (atom_style
// sphere/granular): a periodic box from 0 to L along each axis, and under "Atoms" one row per
// sphere, `id type diameter density x y z`, SI units, type 1 coarse and 2 fine: the format
// make_packing writes (a cube). Read by dem_bench, read and written by compress_packing and
// tile_packing.
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace suffusion::bench {

struct SphereRow {
  long id = 0;
  int type = 0;  // 1 coarse, 2 fine
  double diameter_m = 0.0;
  double density_kg_m3 = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct PackingFile {
  Eigen::Vector3d box_m = Eigen::Vector3d::Zero();  // the periodic box [0, box_m.x) x [0, box_m.y) x ...
  std::vector<SphereRow> spheres;
};

inline PackingFile read_packing_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open packing " + path);
  PackingFile packing;
  std::string line;
  std::size_t atoms = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    double lo = 0.0, hi = 0.0;
    if (line.find("atoms") != std::string::npos) atoms = std::stoul(line);
    for (int a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      if (line.find(axis + "lo " + axis + "hi") != std::string::npos && (words >> lo >> hi)) {
        if (lo != 0.0) throw std::runtime_error("bad packing " + path + ": " + axis + "lo must be 0 (a box from 0 to L)");
        packing.box_m[a] = hi;
      }
    }
    if (line.rfind("Atoms", 0) == 0) break;
  }
  while (packing.spheres.size() < atoms && std::getline(in, line)) {
    std::istringstream words(line);
    SphereRow r;
    if (words >> r.id >> r.type >> r.diameter_m >> r.density_kg_m3 >> r.position_m.x() >> r.position_m.y() >>
        r.position_m.z()) {
      packing.spheres.push_back(r);
    }
  }
  if (atoms == 0 || packing.spheres.size() != atoms || !(packing.box_m.minCoeff() > 0.0)) {
    throw std::runtime_error("bad packing " + path + ": expected a box (xlo xhi, ylo yhi, zlo zhi) and " + std::to_string(atoms) +
                             " rows `id type diameter density x y z` under Atoms");
  }
  return packing;
}

// Written to PATH.tmp and renamed: a killed run leaves the old file or the whole new one.
inline void write_packing_file(const std::string& path, const PackingFile& packing, const std::string& title) {
  const std::string part = path + ".tmp";
  std::FILE* out = std::fopen(part.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + part);
  std::fprintf(out, "%s\n\n%zu atoms\n2 atom types\n\n", title.c_str(), packing.spheres.size());
  for (int a = 0; a < 3; ++a) std::fprintf(out, "0 %.17g %clo %chi\n", packing.box_m[a], "xyz"[a], "xyz"[a]);
  std::fprintf(out, "\nAtoms\n\n");
  for (const SphereRow& r : packing.spheres) {
    std::fprintf(out, "%ld %d %.17g %.17g %.17g %.17g %.17g\n", r.id, r.type, r.diameter_m, r.density_kg_m3,
                 r.position_m.x(), r.position_m.y(), r.position_m.z());
  }
  const bool written = std::fclose(out) == 0;
  if (!written || std::rename(part.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace suffusion::bench
