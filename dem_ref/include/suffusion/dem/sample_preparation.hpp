// RVE sample preparation (thesis §3.2.2, steps 1-2), after the grains were dispersed in a tall
// box (grain_dispersal.hpp) held by six walls (cuboid_walls()):
//   1. precompression: gravity off, the top and bottom walls servoed to a small stress
//      (thesis: 10 kPa), the lateral walls still;
//   2. consolidation: gravity off, all six walls servoed to one isotropic stress (thesis §3.2.1:
//      "each group is initially subjected to isotropic confining pressure"; by default sigma_r);
//   3. loading: gravity off, the walls servoed on from there to the targets (sigma_r, sigma_r,
//      sigma_a) of thesis Table 3.1 (§3.2.1: sigma_r held while sigma_a is raised or lowered);
//      skipped where the consolidation reached the targets already;
//   4. gravity balance: gravity on along -z, the servos holding the targets (skipped when
//      gravity is 0), until the fines have settled too: the coordination number steady over a
//      window (equilibrium.hpp; the thesis balances 4 s).
// Scenes of one seed and one isotropic stress are the same sample up to their loading, so their
// differences are the stress states' alone (a paired design).
// A lower grain friction during the stages than in the test packs a denser sample (the
// common DEM way to set the density of a sample: Thornton 2000, Salot et al. 2009).
// Each stage ends at equilibrium (equilibrium.hpp); one that does not reach it within its
// maximum time stops the preparation with std::runtime_error naming what was not met.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "suffusion/dem/equilibrium.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

struct PreparationSettings {
  double precompression_stress_Pa = 10e3;
  double axial_stress_Pa = 50e3;      // sigma_a (z)
  double radial_stress_Pa = 50e3;     // sigma_r (x and y)
  std::optional<double> isotropic_stress_Pa;  // of the consolidation; none: sigma_r
  double gravity_m_s2 = 9.81;         // magnitude, along -z; 0: no gravity-balance stage
  // The gravity balance lasts at least this long: grains without contacts (fines loose in
  // the coarse pores) bear on no criterion until gravity has settled them onto others.
  double gravity_balance_min_time_s = 0.01;
  // ... and until the coordination number changed by at most criteria.settling_tolerance over
  // the last window this long (0: not judged): the fines that still find their places raise it
  // long after the skeleton is at rest.
  double gravity_balance_settling_window_s = 0.05;
  double servo_max_speed_m_s = 0.5;
  // Grain-grain friction of every stage (none: the system's as it stands). Lower than the
  // test's, it packs the sample denser; the caller sets the test's friction afterwards.
  std::optional<double> grain_friction;
  EquilibriumCriteria criteria;
};

enum class PreparationStage { precompression = 1, consolidation = 2, loading = 3, gravity_balance = 4 };
const char* stage_name(PreparationStage stage);

// The stages these settings run, in order (loading and gravity balance only where needed).
std::vector<PreparationStage> preparation_stages(const PreparationSettings& settings);

struct StageEnd {
  PreparationStage stage;
  EquilibriumCheck check;
  double time_s;   // system time at the end of the stage
};

// The stages from `first` on (a `first` these settings skip starts at the next they run);
// `observe` sees every check of every stage. A preparation restarted from a checkpoint taken at
// a check resumes at that check's stage, passing the time the stage started at and the check's
// settling (the servos are set anew from the stage's targets, as at its start).
std::vector<StageEnd> prepare_sample(
    DemSystem& system, const PreparationSettings& settings, PreparationStage first = PreparationStage::precompression,
    const std::function<void(PreparationStage, const EquilibriumCheck&)>& observe = {},
    double first_stage_start_s = -1.0, const Settling& first_stage_settling = {});

// Void ratio of the spheres inside the cuboid of the system's first six walls:
// (V_box - V_s) / V_s with V_s the spheres' volume (thesis Eq 4.1).
double cuboid_void_ratio(const DemSystem& system);

}  // namespace suffusion::dem
