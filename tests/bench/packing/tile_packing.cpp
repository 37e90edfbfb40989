// tile_packing: a larger periodic packing made of copies of a periodic one, NX x NY x NZ of them
// side by side (ids renumbered from 1). A periodic packing in equilibrium tiles into one in
// equilibrium: every sphere keeps the same neighbours at the same distances, the copies'
// boundaries being the old periodic ones. The 100,000-sphere jammed benchmark packing is five
// copies of the 20,000-sphere one along x (tests/bench/liggghts/README.md): jamming 100,000
// spheres afresh takes compress_packing more than an hour on two cores, and the throughput
// depends on the contacts per sphere and the memory footprint, which the tiling gives.
//
// Usage:  build/ci/tests/tile_packing IN.data OUT.data NX NY NZ
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "packing/lammps_data.hpp"

int main(int argc, char** argv) try {
  if (argc != 6) {
    std::fprintf(stderr, "usage: tile_packing IN.data OUT.data NX NY NZ (copies along each axis, >= 1)\n");
    return 2;
  }
  const Eigen::Array3i copies(std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  if (!(copies.minCoeff() >= 1)) {
    std::fprintf(stderr, "tile_packing: NX, NY, NZ must be integers >= 1\n");
    return 2;
  }
  const suffusion::bench::PackingFile in = suffusion::bench::read_packing_file(argv[1]);
  suffusion::bench::PackingFile out;
  out.box_m = (in.box_m.array() * copies.cast<double>()).matrix();
  long id = 0;
  for (int x = 0; x < copies.x(); ++x) {
    for (int y = 0; y < copies.y(); ++y) {
      for (int z = 0; z < copies.z(); ++z) {
        const Eigen::Vector3d shift = (in.box_m.array() * Eigen::Array3d(x, y, z)).matrix();
        for (suffusion::bench::SphereRow row : in.spheres) {
          row.id = ++id;
          row.position_m += shift;
          out.spheres.push_back(row);
        }
      }
    }
  }
  const std::string title = "tiled " + std::string(argv[3]) + " x " + argv[4] + " x " + argv[5] + " from " + argv[1];
  suffusion::bench::write_packing_file(argv[2], out, title);
  std::printf("wrote %s: %zu spheres, box %.6f x %.6f x %.6f mm\n", argv[2], out.spheres.size(), 1e3 * out.box_m.x(),
              1e3 * out.box_m.y(), 1e3 * out.box_m.z());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "tile_packing: %s\n", e.what());
  return 1;
}
