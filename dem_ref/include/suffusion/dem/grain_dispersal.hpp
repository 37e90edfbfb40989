// Step 1 of the sample preparation (thesis §3.2.2): the grains of a gap-graded mixture
// dispersed at random, without overlaps, in a tall box. Diameters are uniform by number
// within each fraction (thesis §3.2.1: coarse 1.8-2.0 mm, fine 0.30-0.33 mm); fines are drawn
// until their share of the solid mass reaches the fines content f_c (by mass), so the sample's
// f_c is met to within one fine grain. The box has a square cross-section, its height
// `height_to_width` times its width (thesis: 80 mm / 15 mm), and its size makes the solids
// fill `solid_fraction` of it (thesis: about 0.17 for 55,000 grains in 15 x 15 x 80 mm).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "suffusion/dem/particles.hpp"

namespace suffusion::dem {

struct Grading {
  double coarse_diameter_min_m = 1.8e-3;
  double coarse_diameter_max_m = 2.0e-3;
  double fine_diameter_min_m = 0.30e-3;
  double fine_diameter_max_m = 0.33e-3;
  double fines_content = 0.25;           // mass of fines / mass of solids, in (0, 1)
  double density_kg_m3 = 2650.0;
  std::size_t coarse_grains = 200;
};

struct DispersedSample {
  Particles particles;                   // coarse grains first, then fines
  Eigen::Vector3d lower_m, upper_m;      // the box
  double solid_volume_m3 = 0.0;
  double fines_content = 0.0;            // as drawn, by mass
};

// Throws std::invalid_argument for an inconsistent grading (named) and std::runtime_error
// when the box is too full to place a grain at random (lower the solid fraction).
DispersedSample disperse_grains(const Grading& grading, double solid_fraction, double height_to_width,
                                std::uint64_t seed);

}  // namespace suffusion::dem
