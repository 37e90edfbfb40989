// ParaView output of a DEM system: VTK XML PolyData files (.vtp) and a collection file (.pvd)
// that lists the snapshots with their times.
//
// Spheres: one vertex per sphere at its centre, with the point data
//   radius_m, diameter_m, velocity_m_s (3), angular_velocity_rad_s (3), force_N (3),
//   grain (0 coarse, 1 fine), id (the sphere's index in the system at that step).
// In ParaView: Glyph filter, glyph type Sphere, scale by diameter_m, scale factor 1.
// Walls: the infinite planes drawn as square quads of a given half side, centred on the
// spheres' centroid projected onto each plane, with the cell data normal_force_N, servo and
// sieve (0 or 1) and velocity_m_s (3).
//
// The data are ASCII, each double written with 17 significant digits (it reads back exactly):
// larger than binary, but simple and readable by any XML tool.
//
// The collection file is rewritten whole each time a snapshot is added, to a temporary beside
// it that is flushed to disk and renamed over it: a run killed at any moment leaves a valid
// .pvd listing the snapshots written before.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

// Throw std::runtime_error naming the file when it cannot be written.
void write_spheres_vtp(const std::filesystem::path& file, const DemSystem& system);
void write_walls_vtp(const std::filesystem::path& file, const DemSystem& system,
                     double half_side_m);

struct ParaViewSnapshot {
  double time_s;
  int part;          // 0 spheres, 1 walls
  std::string file;  // relative to the .pvd's directory
};

// A series of snapshots in `directory`: NAME_<step>.vtp (spheres) and, when walls are drawn,
// NAME_walls_<step>.vtp, listed in NAME.pvd. An existing NAME.pvd is resumed: its entries are
// kept, and adding a snapshot drops those at or after its time (a run restarted from a
// checkpoint rewrites what followed the checkpoint).
class ParaViewSeries {
 public:
  // wall_half_side_m: the half side of the wall quads; 0 draws no walls.
  ParaViewSeries(std::filesystem::path directory, std::string name = "spheres",
                 double wall_half_side_m = 0.0);

  // Writes the snapshot of the system's current state and rewrites the .pvd.
  void add(const DemSystem& system);

  const std::vector<ParaViewSnapshot>& snapshots() const { return snapshots_; }
  std::filesystem::path collection_file() const { return directory_ / (name_ + ".pvd"); }

 private:
  void write_collection() const;

  std::filesystem::path directory_;
  std::string name_;
  double wall_half_side_m_;
  std::vector<ParaViewSnapshot> snapshots_;
};

}  // namespace suffusion::dem
