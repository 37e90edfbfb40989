#include "suffusion/dem/dem_scene.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <stdexcept>
#include <string>

#include "suffusion/common/format.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion {

namespace config {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double millimetre = 1e-3;


std::vector<KeySpec> dem_keys() {
  using K = ValueKind;
  using namespace units;
  return {
      {"kind", K::text, "-", 1.0, {}, true, {}, {"dem"}, "scene kind"},
      {"name", K::text, "-", 1.0, {}, true, {}, {}, "scene name, written into run files"},
      {"description", K::text, "-", 1.0, std::string(), false, {}, {}, "free text"},
      {"seed", K::integer, "-", 1.0, std::int64_t{1}, false, closed(0, 2147483647.0), {},
       "random seed of the grain dispersal; with it and the thread count a scene fixes its run"},
      {"threads", K::integer, "-", 1.0, std::int64_t{1}, false, closed(1, 256), {},
       "OpenMP threads; results are bit-identical for a given count, not across counts"},

      {"sample.coarse_diameter_min", K::real, "mm", millimetre, 1.8, false, left_open(0.0, 100.0), {},
       "smallest coarse grain (thesis §3.2.1: 1.8 mm)"},
      {"sample.coarse_diameter_max", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
       "largest coarse grain (thesis: 2.0 mm)"},
      {"sample.fine_diameter_min", K::real, "mm", millimetre, 0.30, false, left_open(0.0, 100.0), {},
       "smallest fine grain (thesis: 0.30 mm)"},
      {"sample.fine_diameter_max", K::real, "mm", millimetre, 0.33, false, left_open(0.0, 100.0), {},
       "largest fine grain (thesis: 0.33 mm)"},
      {"sample.fines_content", K::real, "-", 1.0, 0.25, false, open(0.0, 1.0), {},
       "fines content by mass (thesis: 0.25)"},
      {"sample.density", K::real, "kg/m^3", kilogram_per_cubic_metre, 2650.0, false, closed(500.0, 20000.0), {},
       "grain density (thesis Table 3.2: 2650)"},
      {"sample.coarse_grains", K::integer, "-", 1.0, std::int64_t{750}, false, closed(1, 1e7), {},
       "number of coarse grains; the fines follow from the fines content (750 coarse grains: about "
       "55,000 grains with the default grading, the thesis' sample)"},
      {"sample.fidelity", K::integer, "-", 1.0, std::int64_t{1}, false, closed(1, 1000), {},
       "multiplies sample.coarse_grains (and with them the fines): 1 = the scene as scaled; "
       "`suffusion dem --fidelity F` overrides it"},
      {"sample.initial_solid_fraction", K::real, "-", 1.0, 0.17, false, left_open(0.0, 0.45), {},
       "solid fraction of the dispersal box (thesis: 15 x 15 x 80 mm, about 0.17)"},
      {"sample.initial_height_to_width", K::real, "-", 1.0, 80.0 / 15.0, false, closed(0.1, 100.0), {},
       "height / width of the dispersal box, square in plan (thesis: 80 / 15)"},

      {"material.young_modulus", K::real, "Pa", pascal, 1e8, false, left_open(0.0, 1e13), {},
       "grain Young's modulus E (thesis Table 3.2: 1e8)"},
      {"material.poisson_ratio", K::real, "-", 1.0, 0.3, false, closed(0.0, 0.49), {}, "grain Poisson's ratio"},
      {"material.friction", K::real, "-", 1.0, 0.5, false, closed(0.0, 10.0), {}, "grain-grain friction coefficient"},
      {"material.restitution", K::real, "-", 1.0, 0.3, false, left_open(0.0, 1.0), {},
       "normal coefficient of restitution"},
      {"material.rolling_friction", K::real, "-", 1.0, 0.1, false, closed(0.0, 10.0), {},
       "rolling resistance coefficient mu_r (thesis Table 6.1: 0.1; 0 for none)"},
      {"wall.young_modulus", K::real, "Pa", pascal, 1e10, false, left_open(0.0, 1e13), {},
       "wall Young's modulus (thesis Table 3.2: 1e10)"},
      {"wall.poisson_ratio", K::real, "-", 1.0, 0.3, false, closed(0.0, 0.49), {}, "wall Poisson's ratio"},
      {"wall.friction", K::real, "-", 1.0, 0.0, false, closed(0.0, 10.0), {},
       "grain-wall friction coefficient (thesis Table 3.2: 0; smooth walls keep the wall stresses principal)"},

      {"time.step", K::real, "s", second, 2e-7, false, left_open(0.0, 1.0), {}, "DEM time step (thesis Table 3.2: 2e-7)"},
      {"time.rayleigh_fraction", K::real, "-", 1.0, 0.2, false, left_open(0.0, 1.0), {},
       "the time step may be at most this fraction of the smallest grain's Rayleigh time step"},

      {"stress.axial", K::real, "kPa", kilopascal, 50.0, false, left_open(0.0, 1e5), {},
       "target axial stress sigma_a (z, the flow axis; thesis Table 3.1)"},
      {"stress.radial", K::real, "kPa", kilopascal, 50.0, false, left_open(0.0, 1e5), {},
       "target radial stress sigma_r (x and y; thesis Table 3.1)"},
      {"stress.isotropic", K::real, "kPa", kilopascal, {}, false, left_open(0.0, 1e5), {},
       "isotropic stress the sample is consolidated to before it is loaded to the axial and radial "
       "stresses (default: stress.radial, as thesis §3.2.1: sigma_r held while sigma_a is raised or "
       "lowered); scenes of one seed and one isotropic stress share the sample up to that loading"},

      {"preparation.precompression_stress", K::real, "kPa", kilopascal, 10.0, false, left_open(0.0, 1e5), {},
       "axial stress of the first compression, lateral walls still (thesis §3.2.2: 10 kPa)"},
      {"preparation.friction", K::real, "-", 1.0, {}, false, closed(0.0, 10.0), {},
       "grain-grain friction coefficient during the preparation stages (default: material.friction); "
       "a lower one packs the sample denser, the test then runs at material.friction"},
      {"preparation.servo_max_speed", K::real, "m/s", metre_per_second, 0.5, false, left_open(0.0, 100.0), {},
       "top speed of a servoed wall during preparation"},
      {"preparation.gravity", K::real, "m/s^2", 1.0, 9.81, false, closed(0.0, 1000.0), {},
       "gravity of the gravity-balance stage (along -z; 0 skips the stage)"},
      {"preparation.gravity_balance_min_time", K::real, "s", second, 0.01, false, closed(0.0, 1e3), {},
       "the gravity balance lasts at least this long, so that fines loose in the pores settle "
       "(a free fall through a 0.5 mm pore takes 0.01 s; the thesis ran 4 s)"},
      {"preparation.settling_window", K::real, "s", second, 0.05, false, closed(0.0, 1e3), {},
       "... and until the coordination number changed by at most preparation.settling_tolerance over "
       "the last window this long: fines still finding their places raise it after the skeleton is at "
       "rest (0: not judged)"},
      {"preparation.settling_tolerance", K::real, "-", 1.0, 0.01, false, open(0.0, 1.0), {},
       "relative change of the coordination number over a settling window at which the fines count as settled"},
      {"preparation.stress_tolerance", K::real, "-", 1.0, 0.02, false, open(0.0, 1.0), {},
       "a stage ends with every servoed stress within this fraction of its target"},
      {"preparation.unbalanced_force_ratio", K::real, "-", 1.0, 0.01, false, open(0.0, 1.0), {},
       "... and mean net force on a grain / mean contact force at most this"},
      {"preparation.kinetic_energy_ratio", K::real, "-", 1.0, 1e-3, false, open(0.0, 1.0), {},
       "... and kinetic energy / elastic energy of the contacts at most this"},
      {"preparation.stage_max_time", K::real, "s", second, 1.0, false, left_open(0.0, 1e3), {},
       "simulated time after which a stage that has not ended fails the run"},
      {"preparation.check_interval", K::integer, "-", 1.0, std::int64_t{500}, false, closed(1, 1e9), {},
       "steps between the checks of a stage's end (each check is one series row)"},

      {"test.type", K::text, "-", 1.0, std::string("none"), false, {}, {"none", "drained_triaxial", "suffusion"},
       "what follows the preparation: nothing, a strain-controlled drained triaxial test, or the "
       "suffusion test (upward seepage, sieve on top; keys [erosion])"},
      {"test.axial_strain_rate", K::real, "1/s", 1.0, 0.5, false, left_open(0.0, 1e3), {},
       "engineering axial strain rate (quasi-static while rate x d x sqrt(density / p') << 1)"},
      {"test.final_axial_strain", K::real, "-", 1.0, 0.2, false, open(0.0, 0.9), {}, "the test ends at this axial strain"},
      {"test.servo_max_speed", K::real, "m/s", metre_per_second, 0.05, false, left_open(0.0, 100.0), {},
       "top speed of the lateral walls holding sigma_r"},

      {"erosion.fluid_model", K::text, "-", 1.0, std::string("seepage"), false, {}, {"seepage", "navier_stokes"},
       "seepage: steady Darcy-Forchheimer flow each fluid step (Re_p << 1); navier_stokes: volume-averaged "
       "Navier-Stokes with the fluid's inertia (docs/cfd.md)"},
      {"erosion.drag", K::text, "-", 1.0, std::string("gidaspow_lu"), false, {},
       {"gidaspow_lu", "ergun", "wen_yu", "di_felice"}, "drag law (thesis Eqs 2.10-2.14; Di Felice 1994)"},
      {"erosion.fluid_density", K::real, "kg/m^3", kilogram_per_cubic_metre, 998.0, false, closed(500.0, 2000.0), {},
       "water density (thesis Table 3.2)"},
      {"erosion.fluid_viscosity", K::real, "Pa s", 1.0, 1e-3, false, left_open(0.0, 1.0), {},
       "dynamic viscosity (thesis Table 3.2)"},
      {"erosion.schedule", K::text, "-", 1.0, std::string("cfd_dem_staged"), false, {}, {"cfd_dem_staged", "constant"},
       "cfd_dem_staged: thesis Fig 3.5 (0.1 per stage up to 0.5, 0.15 up to 1.1, 0.3 up to 2, 0.5 up to 10); "
       "constant: erosion.gradient"},
      {"erosion.stage_duration", K::real, "s", second, 0.5, false, left_open(0.0, 100.0), {},
       "length of a stage of cfd_dem_staged (thesis: 0.5 s; shorter compresses the schedule in time)"},
      {"erosion.gradient", K::real, "-", 1.0, 1.0, false, closed(0.0, 100.0), {},
       "hydraulic gradient of the constant schedule"},
      {"erosion.duration", K::real, "s", second, 14.0, false, left_open(0.0, 1e3), {},
       "simulated time of the test (thesis: 14 s)"},
      {"erosion.fluid_cell", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
       "target side of the fluid cells (thesis: 2 mm, the largest grain)"},
      {"erosion.void_fraction_smoothing", K::integer, "-", 1.0, std::int64_t{0}, false, closed(0, 100), {},
       "passes of the volume-conserving smoothing of the void fraction (0: none)"},
      {"erosion.dem_steps_per_fluid_step", K::integer, "-", 1.0, std::int64_t{100}, false, closed(1, 1e6), {},
       "DEM steps between seepage solutions (thesis Table 3.2: 2e-5 s / 2e-7 s)"},
      {"erosion.sieve_opening", K::real, "mm", millimetre, 0.825, false, left_open(0.0, 100.0), {},
       "side of the sieve's square openings (thesis: 2.5 x the largest fine, below the smallest coarse grain)"},
      {"erosion.sieve_bar", K::real, "mm", millimetre, 0.33, false, left_open(0.0, 100.0), {},
       "width of the sieve's bars between openings"},
      {"erosion.surface_layer", K::real, "mm", millimetre, 2.0, false, left_open(0.0, 100.0), {},
       "fines this far below the sieve make the surface velocity (thesis §3.3.3)"},

      {"output.interval", K::integer, "-", 1.0, std::int64_t{1000}, false, closed(1, 1e9), {},
       "steps between the triaxial test's series rows"},
      {"output.snapshots", K::integer, "-", 1.0, std::int64_t{10}, false, closed(0, 1e6), {},
       "ParaView snapshots over the triaxial test (one is also written at the end of each "
       "preparation stage)"},
      {"output.checkpoint_interval", K::real, "s", second, 60.0, false, left_open(0.0, 1e6), {},
       "wall-clock time between checkpoints in the run file"},
      {"output.file", K::text, "-", 1.0, std::string(), false, {}, {},
       "run file to write; empty: runs/<name>.h5 (ParaView files in runs/<name>.vtk/)"},
  };
}

void check_dem(const SceneTable& table, std::vector<Diagnostic>& out) {
  const std::string& name = table.text("name");
  if (name.empty() || name == "." || name == ".." ||
      !std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
      })) {
    out.push_back(table.diagnose("name", "key 'name' = \"" + name +
                                             "\": use letters, digits, '.', '_' and '-' only "
                                             "(the name becomes the run file's name)"));
  }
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
      dem_keys(), check_dem};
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
  s.name = t.text("name");
  s.description = t.text("description");
  s.seed = t.integer("seed");
  s.threads = t.integer("threads");
  s.coarse_diameter_min_m = t.real("sample.coarse_diameter_min");
  s.coarse_diameter_max_m = t.real("sample.coarse_diameter_max");
  s.fine_diameter_min_m = t.real("sample.fine_diameter_min");
  s.fine_diameter_max_m = t.real("sample.fine_diameter_max");
  s.fines_content = t.real("sample.fines_content");
  s.density_kg_m3 = t.real("sample.density");
  s.fidelity = t.integer("sample.fidelity");
  s.coarse_grains = t.integer("sample.coarse_grains") * s.fidelity;
  s.initial_solid_fraction = t.real("sample.initial_solid_fraction");
  s.initial_height_to_width = t.real("sample.initial_height_to_width");
  s.young_modulus_Pa = t.real("material.young_modulus");
  s.poisson_ratio = t.real("material.poisson_ratio");
  s.friction = t.real("material.friction");
  s.restitution = t.real("material.restitution");
  s.rolling_friction = t.real("material.rolling_friction");
  s.wall_young_modulus_Pa = t.real("wall.young_modulus");
  s.wall_poisson_ratio = t.real("wall.poisson_ratio");
  s.wall_friction = t.real("wall.friction");
  s.time_step_s = t.real("time.step");
  s.rayleigh_fraction = t.real("time.rayleigh_fraction");
  s.axial_stress_Pa = t.real("stress.axial");
  s.radial_stress_Pa = t.real("stress.radial");
  if (t.given("stress.isotropic")) s.isotropic_stress_Pa = t.real("stress.isotropic");
  s.precompression_stress_Pa = t.real("preparation.precompression_stress");
  s.preparation_friction =
      t.given("preparation.friction") ? t.real("preparation.friction") : s.friction;
  s.servo_max_speed_m_s = t.real("preparation.servo_max_speed");
  s.gravity_m_s2 = t.real("preparation.gravity");
  s.gravity_balance_min_time_s = t.real("preparation.gravity_balance_min_time");
  s.settling_window_s = t.real("preparation.settling_window");
  s.settling_tolerance = t.real("preparation.settling_tolerance");
  s.stress_tolerance = t.real("preparation.stress_tolerance");
  s.unbalanced_force_ratio = t.real("preparation.unbalanced_force_ratio");
  s.kinetic_energy_ratio = t.real("preparation.kinetic_energy_ratio");
  s.stage_max_time_s = t.real("preparation.stage_max_time");
  s.check_interval = t.integer("preparation.check_interval");
  const std::string& test = t.text("test.type");
  s.test = test == "drained_triaxial" ? DemScene::Test::drained_triaxial
           : test == "suffusion"      ? DemScene::Test::suffusion
                                      : DemScene::Test::none;
  s.fluid_model = t.text("erosion.fluid_model");
  s.drag_law = t.text("erosion.drag");
  s.fluid_density_kg_m3 = t.real("erosion.fluid_density");
  s.fluid_viscosity_Pa_s = t.real("erosion.fluid_viscosity");
  s.schedule = t.text("erosion.schedule");
  s.stage_duration_s = t.real("erosion.stage_duration");
  s.constant_gradient = t.real("erosion.gradient");
  s.erosion_duration_s = t.real("erosion.duration");
  s.fluid_cell_m = t.real("erosion.fluid_cell");
  s.void_fraction_smoothing = t.integer("erosion.void_fraction_smoothing");
  s.dem_steps_per_fluid_step = t.integer("erosion.dem_steps_per_fluid_step");
  s.sieve_opening_m = t.real("erosion.sieve_opening");
  s.sieve_pitch_m = s.sieve_opening_m + t.real("erosion.sieve_bar");
  s.surface_layer_m = t.real("erosion.surface_layer");
  s.axial_strain_rate_1_s = t.real("test.axial_strain_rate");
  s.final_axial_strain = t.real("test.final_axial_strain");
  s.triaxial_servo_max_speed_m_s = t.real("test.servo_max_speed");
  s.output_interval = t.integer("output.interval");
  s.snapshots = t.integer("output.snapshots");
  s.checkpoint_interval_s = t.real("output.checkpoint_interval");
  s.scene_toml = t.text();
  s.run_file = t.text("output.file").empty() ? "runs/" + s.name + ".h5" : t.text("output.file");
  return s;
}

}  // namespace suffusion
