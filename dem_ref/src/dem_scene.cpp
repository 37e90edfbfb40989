#include "suffusion/dem/dem_scene.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <stdexcept>
#include <string>

#include "suffusion/common/format.hpp"
#include "suffusion/common/output_bounds.hpp"
#include "suffusion/common/scene_binding.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double millimetre = 1e-3;


const std::vector<BoundKey<DemScene>>& dem_keys() {
  using K = ValueKind;
  using namespace units;
  static const std::vector<BoundKey<DemScene>> keys = {
      {{"kind", K::text, "-", 1.0, {}, true, {}, {"dem"}, "scene kind"}, by_hand},
      {{"name", K::name, "-", 1.0, {}, true, {}, {}, "scene name, written into run files"}, &DemScene::name},
      {{"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"}, &DemScene::description},
      {{"seed", K::integer, "-", 1.0, std::int64_t{1}, false, closed(0, 2147483647.0), {},
        "random seed of the grain dispersal; with it and the thread count a scene fixes its run"}, &DemScene::seed},
      {{"threads", K::integer, "-", 1.0, std::int64_t{1}, false, closed(1, 256), {},
        "OpenMP threads; results are bit-identical for a given count, not across counts"}, &DemScene::threads},

      {{"sample.coarse_diameter_min", K::real, "mm", millimetre, 1.8, false, left_open(0.0, 100.0), {},
        "smallest coarse grain (thesis §3.2.1: 1.8 mm)"}, &DemScene::coarse_diameter_min_m},
      {{"sample.coarse_diameter_max", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
        "largest coarse grain (thesis: 2.0 mm)"}, &DemScene::coarse_diameter_max_m},
      {{"sample.fine_diameter_min", K::real, "mm", millimetre, 0.30, false, left_open(0.0, 100.0), {},
        "smallest fine grain (thesis: 0.30 mm)"}, &DemScene::fine_diameter_min_m},
      {{"sample.fine_diameter_max", K::real, "mm", millimetre, 0.33, false, left_open(0.0, 100.0), {},
        "largest fine grain (thesis: 0.33 mm)"}, &DemScene::fine_diameter_max_m},
      {{"sample.fines_content", K::real, "-", 1.0, 0.25, false, open(0.0, 1.0), {},
        "fines content by mass (thesis: 0.25)"}, &DemScene::fines_content},
      {{"sample.density", K::real, "kg/m^3", kilogram_per_cubic_metre, 2650.0, false, closed(500.0, 20000.0), {},
        "grain density (thesis Table 3.2: 2650)"}, &DemScene::density_kg_m3},
      {{"sample.coarse_grains", K::integer, "-", 1.0, std::int64_t{750}, false, closed(1, 1e7), {},
        "number of coarse grains; the fines follow from the fines content (750 coarse grains: about "
        "55,000 grains with the default grading, the thesis' sample)"}, by_hand},
      {{"sample.fidelity", K::integer, "-", 1.0, std::int64_t{1}, false, closed(1, 1000), {},
        "multiplies sample.coarse_grains (and with them the fines): 1 = the scene as scaled; "
        "`suffusion dem --fidelity F` overrides it"}, &DemScene::fidelity},
      {{"sample.initial_solid_fraction", K::real, "-", 1.0, 0.17, false, left_open(0.0, 0.45), {},
        "solid fraction of the dispersal box (thesis: 15 x 15 x 80 mm, about 0.17)"}, &DemScene::initial_solid_fraction},
      {{"sample.initial_height_to_width", K::real, "-", 1.0, 80.0 / 15.0, false, closed(0.1, 100.0), {},
        "height / width of the dispersal box, square in plan (thesis: 80 / 15)"}, &DemScene::initial_height_to_width},

      {{"material.young_modulus", K::real, "Pa", pascal, 1e8, false, left_open(0.0, 1e13), {},
        "grain Young's modulus E (thesis Table 3.2: 1e8)"}, &DemScene::young_modulus_Pa},
      {{"material.poisson_ratio", K::real, "-", 1.0, 0.3, false, closed(0.0, 0.49), {}, "grain Poisson's ratio"}, &DemScene::poisson_ratio},
      {{"material.friction", K::real, "-", 1.0, 0.5, false, closed(0.0, 10.0), {}, "grain-grain friction coefficient"}, &DemScene::friction},
      {{"material.restitution", K::real, "-", 1.0, 0.3, false, left_open(0.0, 1.0), {},
        "normal coefficient of restitution"}, &DemScene::restitution},
      {{"material.rolling_friction", K::real, "-", 1.0, 0.1, false, closed(0.0, 10.0), {},
        "rolling resistance coefficient mu_r (thesis Table 6.1: 0.1; 0 for none)"}, &DemScene::rolling_friction},
      {{"wall.young_modulus", K::real, "Pa", pascal, 1e10, false, left_open(0.0, 1e13), {},
        "wall Young's modulus (thesis Table 3.2: 1e10)"}, &DemScene::wall_young_modulus_Pa},
      {{"wall.poisson_ratio", K::real, "-", 1.0, 0.3, false, closed(0.0, 0.49), {}, "wall Poisson's ratio"}, &DemScene::wall_poisson_ratio},
      {{"wall.friction", K::real, "-", 1.0, 0.0, false, closed(0.0, 10.0), {},
        "grain-wall friction coefficient (thesis Table 3.2: 0; smooth walls keep the wall stresses principal)"}, &DemScene::wall_friction},

      {{"time.step", K::real, "s", second, 2e-7, false, left_open(0.0, 1.0), {}, "DEM time step (thesis Table 3.2: 2e-7)"}, &DemScene::time_step_s},
      {{"time.rayleigh_fraction", K::real, "-", 1.0, 0.2, false, left_open(0.0, 1.0), {},
        "the time step may be at most this fraction of the smallest grain's Rayleigh time step"}, &DemScene::rayleigh_fraction},

      {{"stress.axial", K::real, "kPa", kilopascal, 50.0, false, left_open(0.0, 1e5), {},
        "target axial stress sigma_a (z, the flow axis; thesis Table 3.1)"}, &DemScene::axial_stress_Pa},
      {{"stress.radial", K::real, "kPa", kilopascal, 50.0, false, left_open(0.0, 1e5), {},
        "target radial stress sigma_r (x and y; thesis Table 3.1)"}, &DemScene::radial_stress_Pa},
      {{"stress.isotropic", K::real, "kPa", kilopascal, {}, false, left_open(0.0, 1e5), {},
        "isotropic stress the sample is consolidated to before it is loaded to the axial and radial "
        "stresses (default: stress.radial, as thesis §3.2.1: sigma_r held while sigma_a is raised or "
        "lowered); scenes of one seed and one isotropic stress share the sample up to that loading"}, by_hand},

      {{"preparation.precompression_stress", K::real, "kPa", kilopascal, 10.0, false, left_open(0.0, 1e5), {},
        "axial stress of the first compression, lateral walls still (thesis §3.2.2: 10 kPa)"}, &DemScene::precompression_stress_Pa},
      {{"preparation.friction", K::real, "-", 1.0, {}, false, closed(0.0, 10.0), {},
        "grain-grain friction coefficient during the preparation stages (default: material.friction); "
        "a lower one packs the sample denser, the test then runs at material.friction"}, by_hand},
      {{"preparation.servo_max_speed", K::real, "m/s", metre_per_second, 0.5, false, left_open(0.0, 100.0), {},
        "top speed of a servoed wall during preparation"}, &DemScene::servo_max_speed_m_s},
      {{"preparation.gravity", K::real, "m/s^2", 1.0, 9.81, false, closed(0.0, 1000.0), {},
        "gravity of the gravity-balance stage (along -z; 0 skips the stage)"}, &DemScene::gravity_m_s2},
      {{"preparation.gravity_balance_min_time", K::real, "s", second, 0.01, false, closed(0.0, 1e3), {},
        "the gravity balance lasts at least this long, so that fines loose in the pores settle "
        "(a free fall through a 0.5 mm pore takes 0.01 s; the thesis ran 4 s)"}, &DemScene::gravity_balance_min_time_s},
      {{"preparation.settling_window", K::real, "s", second, 0.05, false, closed(0.0, 1e3), {},
        "... and until the coordination number changed by at most preparation.settling_tolerance over "
        "the last window this long: fines still finding their places raise it after the skeleton is at "
        "rest (0: not judged)"}, &DemScene::settling_window_s},
      {{"preparation.settling_tolerance", K::real, "-", 1.0, 0.01, false, open(0.0, 1.0), {},
        "relative change of the coordination number over a settling window at which the fines count as settled"}, &DemScene::settling_tolerance},
      {{"preparation.stress_tolerance", K::real, "-", 1.0, 0.02, false, open(0.0, 1.0), {},
        "a stage ends with every servoed stress within this fraction of its target"}, &DemScene::stress_tolerance},
      {{"preparation.unbalanced_force_ratio", K::real, "-", 1.0, 0.01, false, open(0.0, 1.0), {},
        "... and mean net force on a grain / mean contact force at most this"}, &DemScene::unbalanced_force_ratio},
      {{"preparation.kinetic_energy_ratio", K::real, "-", 1.0, 1e-3, false, open(0.0, 1.0), {},
        "... and kinetic energy / elastic energy of the contacts at most this"}, &DemScene::kinetic_energy_ratio},
      {{"preparation.stage_max_time", K::real, "s", second, 1.0, false, left_open(0.0, 1e3), {},
        "simulated time after which a stage that has not ended fails the run"}, &DemScene::stage_max_time_s},
      {{"preparation.check_interval", K::integer, "-", 1.0, std::int64_t{500}, false, closed(1, 1e9), {},
        "steps between the checks of a stage's end (each check is one series row)"}, &DemScene::check_interval},

      {{"test.type", K::text, "-", 1.0, std::string("none"), false, {}, {"none", "drained_triaxial", "suffusion"},
        "what follows the preparation: nothing, a strain-controlled drained triaxial test, or the "
        "suffusion test (upward seepage, sieve on top; keys [erosion])"}, by_hand},
      {{"test.axial_strain_rate", K::real, "1/s", 1.0, 0.5, false, left_open(0.0, 1e3), {},
        "engineering axial strain rate (quasi-static while rate x d x sqrt(density / p') << 1)"}, &DemScene::axial_strain_rate_1_s},
      {{"test.final_axial_strain", K::real, "-", 1.0, 0.2, false, open(0.0, 0.9), {}, "the test ends at this axial strain"}, &DemScene::final_axial_strain},
      {{"test.servo_max_speed", K::real, "m/s", metre_per_second, 0.05, false, left_open(0.0, 100.0), {},
        "top speed of the lateral walls holding sigma_r"}, &DemScene::triaxial_servo_max_speed_m_s},

      {{"erosion.fluid_model", K::text, "-", 1.0, std::string("seepage"), false, {}, {"seepage", "navier_stokes"},
        "seepage: steady Darcy-Forchheimer flow each fluid step (Re_p << 1); navier_stokes: volume-averaged "
        "Navier-Stokes with the fluid's inertia (docs/cfd.md)"}, &DemScene::fluid_model},
      {{"erosion.drag", K::text, "-", 1.0, std::string("gidaspow_lu"), false, {},
        {"gidaspow_lu", "ergun", "wen_yu", "di_felice"}, "drag law (thesis Eqs 2.10-2.14; Di Felice 1994)"}, &DemScene::drag_law},
      {{"erosion.fluid_density", K::real, "kg/m^3", kilogram_per_cubic_metre, 998.0, false, closed(500.0, 2000.0), {},
        "water density (thesis Table 3.2)"}, &DemScene::fluid_density_kg_m3},
      {{"erosion.fluid_viscosity", K::real, "Pa s", 1.0, 1e-3, false, left_open(0.0, 1.0), {},
        "dynamic viscosity (thesis Table 3.2)"}, &DemScene::fluid_viscosity_Pa_s},
      {{"erosion.schedule", K::text, "-", 1.0, std::string("cfd_dem_staged"), false, {}, {"cfd_dem_staged", "constant"},
        "cfd_dem_staged: thesis Fig 3.5 (0.1 per stage up to 0.5, 0.15 up to 1.1, 0.3 up to 2, 0.5 up to 10); "
        "constant: erosion.gradient"}, &DemScene::schedule},
      {{"erosion.stage_duration", K::real, "s", second, 0.5, false, left_open(0.0, 100.0), {},
        "length of a stage of cfd_dem_staged (thesis: 0.5 s; shorter compresses the schedule in time)"}, &DemScene::stage_duration_s},
      {{"erosion.gradient", K::real, "-", 1.0, 1.0, false, closed(0.0, 100.0), {},
        "hydraulic gradient of the constant schedule"}, &DemScene::constant_gradient},
      {{"erosion.duration", K::real, "s", second, 14.0, false, left_open(0.0, 1e3), {},
        "simulated time of the test (thesis: 14 s)"}, &DemScene::erosion_duration_s},
      {{"erosion.fluid_cell", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
        "target side of the fluid cells (thesis: 2 mm, the largest grain)"}, &DemScene::fluid_cell_m},
      {{"erosion.void_fraction_smoothing", K::integer, "-", 1.0, std::int64_t{0}, false, closed(0, 100), {},
        "passes of the volume-conserving smoothing of the void fraction (0: none)"}, &DemScene::void_fraction_smoothing},
      {{"erosion.dem_steps_per_fluid_step", K::integer, "-", 1.0, std::int64_t{100}, false, closed(1, 1e6), {},
        "DEM steps between seepage solutions (thesis Table 3.2: 2e-5 s / 2e-7 s)"}, &DemScene::dem_steps_per_fluid_step},
      {{"erosion.sieve_opening", K::real, "mm", millimetre, 0.825, false, left_open(0.0, 100.0), {},
        "side of the sieve's square openings (thesis: 2.5 x the largest fine, below the smallest coarse grain)"}, &DemScene::sieve_opening_m},
      {{"erosion.sieve_bar", K::real, "mm", millimetre, 0.33, false, left_open(0.0, 100.0), {},
        "width of the sieve's bars between openings"}, by_hand},
      {{"erosion.surface_layer", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
        "fines this far below the sieve make the surface velocity (thesis §3.3.3)"}, &DemScene::surface_layer_m},

      {{"output.interval", K::integer, "-", 1.0, std::int64_t{1000}, false, closed(1, 1e9), {},
        "steps between the triaxial test's series rows"}, &DemScene::output_interval},
      {{"output.snapshots", K::integer, "-", 1.0, std::int64_t{10}, false, closed(0, 1000), {},
        "ParaView snapshots over the triaxial test (one is also written at the end of each "
        "preparation stage)"}, &DemScene::snapshots},
      {{"output.checkpoint_interval", K::real, "s", second, 60.0, false, left_open(0.0, 1e6), {},
        "wall-clock time between checkpoints in the run file"}, &DemScene::checkpoint_interval_s},
      {{"output.file", K::text, "-", 1.0, std::string(), false, {}, {},
        "run file to write; empty: runs/<name>.h5 (ParaView files in runs/<name>.vtk/)"}, by_hand},
  };
  return keys;
}

void check_dem(const SceneTable& table, std::vector<Diagnostic>& out) {
  auto ordered = [&](const std::string& low, const std::string& high) {
    if (table.real(low) > table.real(high)) {
      out.push_back(table.diagnose(high, "key '" + high + "' = " + format_number(table.real(high) / millimetre) +
                                             " mm is below '" + low + "' = " +
                                             format_number(table.real(low) / millimetre) +
                                             " mm; accepted: min <= max"));
    }
  };
  ordered("sample.coarse_diameter_min", "sample.coarse_diameter_max");
  ordered("sample.fine_diameter_min", "sample.fine_diameter_max");
  if (table.real("sample.fine_diameter_max") >= table.real("sample.coarse_diameter_min")) {
    out.push_back(table.diagnose("sample.fine_diameter_max",
                                 "key 'sample.fine_diameter_max' must be below sample.coarse_diameter_min: "
                                 "the fines must be smaller than the coarse grains"));
  }
  if (table.text("test.type") != "drained_triaxial") {
    for (const char* key : {"test.axial_strain_rate", "test.final_axial_strain", "test.servo_max_speed"}) {
      if (table.given(key)) {
        out.push_back(table.diagnose(key, std::string("key '") + key +
                                              "' applies only when test.type = \"drained_triaxial\""));
      }
    }
  }
  // The series rows each test writes: one every output.interval steps (of the DEM in the
  // triaxial test, of the fluid in the suffusion test).
  const double interval = static_cast<double>(table.integer("output.interval"));
  if (table.text("test.type") == "drained_triaxial") {
    const double steps = table.real("test.final_axial_strain") / (table.real("test.axial_strain_rate") * table.real("time.step"));
    check_series_rows(table, "output.interval", steps / interval,
                      "test.final_axial_strain / (test.axial_strain_rate x time.step) / output.interval", out);
  }
  if (table.text("test.type") == "suffusion") {
    const double fluid_steps = table.real("erosion.duration") /
                               (table.real("time.step") * static_cast<double>(table.integer("erosion.dem_steps_per_fluid_step")));
    check_series_rows(table, "output.interval", fluid_steps / interval,
                      "erosion.duration / (time.step x erosion.dem_steps_per_fluid_step) / output.interval", out);
  }
  if (table.text("test.type") == "suffusion") {
    if (table.real("erosion.sieve_opening") <= table.real("sample.fine_diameter_max")) {
      out.push_back(table.diagnose("erosion.sieve_opening", "key 'erosion.sieve_opening' = " +
                                                                format_number(table.real("erosion.sieve_opening") / millimetre) +
                                                                " mm must exceed sample.fine_diameter_max, or no fine can pass"));
    }
    if (table.real("erosion.sieve_opening") >= table.real("sample.coarse_diameter_min")) {
      out.push_back(table.diagnose("erosion.sieve_opening", "key 'erosion.sieve_opening' = " +
                                                                format_number(table.real("erosion.sieve_opening") / millimetre) +
                                                                " mm must be below sample.coarse_diameter_min, or coarse grains pass"));
    }
  }
}

}  // namespace

const SceneSchema& dem_schema() {
  static const SceneSchema schema{
      "dem",
      "A gap-graded RVE prepared by the DEM (thesis §3.2.2) and, optionally, a strain-controlled "
      "drained triaxial test on it.",
      key_specs(dem_keys()), check_dem};
  return schema;
}

}  // namespace config

DemScene at_fidelity(DemScene scene, std::int64_t fidelity) {
  if (fidelity < 1 || fidelity > 1000) {
    throw std::invalid_argument("fidelity " + std::to_string(fidelity) + ": accepted 1 to 1000");
  }
  scene.coarse_grains = scene.coarse_grains / scene.fidelity * fidelity;
  scene.fidelity = fidelity;
  return scene;
}

DemScene make_dem_scene(const config::SceneTable& t) {
  DemScene s;
  config::fill_members(t, config::dem_keys(), s);
  s.coarse_grains = t.integer("sample.coarse_grains") * s.fidelity;
  if (t.given("stress.isotropic")) s.isotropic_stress_Pa = t.real("stress.isotropic");
  s.preparation_friction =
      t.given("preparation.friction") ? t.real("preparation.friction") : s.friction;
  const std::string& test = t.text("test.type");
  s.test = test == "drained_triaxial" ? DemScene::Test::drained_triaxial
           : test == "suffusion"      ? DemScene::Test::suffusion
                                      : DemScene::Test::none;
  s.sieve_pitch_m = s.sieve_opening_m + t.real("erosion.sieve_bar");
  s.scene_toml = t.text();
  s.run_file = t.text("output.file").empty() ? "runs/" + s.name + ".h5" : t.text("output.file");
  return s;
}

}  // namespace suffusion
