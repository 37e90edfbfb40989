#include "suffusion/dem/run_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "checkpoint_fields.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/dem/analysis_output.hpp"
#include "suffusion/dem/cuboid_sample.hpp"
#include "suffusion/dem/erosion_measures.hpp"
#include "suffusion/dem/sample_preparation.hpp"
#include "suffusion/dem/scene_settings.hpp"
#include "suffusion/dem/seepage_erosion.hpp"
#include "suffusion/dem/system_checkpoint.hpp"
#include "suffusion/dem/triaxial_test.hpp"
#include "suffusion/dem/vtk_output.hpp"

namespace suffusion::dem {

namespace {

// The run's phases, as stored in the `phase` series and the checkpoint: the preparation
// stages 1-4 (PreparationStage), the test, done. Checkpoints carry the numbering's version:
// those of the three-stage preparation (test phase 4) are refused rather than misread.
constexpr int test_phase = 5;
constexpr int done_phase = 6;
constexpr std::int64_t phase_numbering = 2;

const std::vector<SeriesSpec>& dem_series() {
  static const std::vector<SeriesSpec> specs{
      {"phase", "-",
       "1 precompression, 2 isotropic consolidation, 3 loading to the target stresses, 4 gravity balance, "
       "5 the test (triaxial or suffusion)"},
      {"stress_x", "Pa", "normal stress on the x walls, compression positive"},
      {"stress_y", "Pa", "normal stress on the y walls"},
      {"stress_z", "Pa", "normal stress on the z walls (axial)"},
      {"void_ratio", "-", "e of the box between the walls (thesis Eq 4.1)"},
      {"unbalanced_force_ratio", "-", "mean net force on a grain / mean contact force"},
      {"kinetic_energy_ratio", "-", "translational kinetic energy / elastic energy of the contacts (preparation)"},
      {"coordination_number", "-", "2 C / N over the sphere-sphere contacts (thesis Eq 3.6)"},
      {"axial_strain", "-", "eps_a of the triaxial test, compression positive (NaN outside it)"},
      {"volumetric_strain", "-", "eps_v of the triaxial test, compaction positive (NaN outside it)"},
      {"mean_stress", "Pa", "p' = (sigma_a + 2 sigma_r) / 3 from the walls"},
      {"deviatoric_stress", "Pa", "q = sigma_a - sigma_r from the walls"},
      {"hydraulic_gradient", "-", "i of the suffusion test (NaN outside it)"},
      {"mass_loss_ratio", "-", "eroded fines mass / initial fines mass (suffusion test)"},
      {"superficial_velocity", "m/s", "q_w / A at the outlet (suffusion test)"},
      {"permeability", "m/s", "hydraulic conductivity k = q / (A i), thesis Eq 4.4 (suffusion test)"},
      {"surface_velocity", "m/s", "mean vertical velocity of the fines near the sieve (thesis §3.3.3)"},
      {"mean_fines_drag", "N", "mean fluid force (drag and pressure gradient) on a fine grain"},
      // The microstructure during the test (NaN in the preparation rows).
      {"coordination_cc", "-", "2 C_cc / N (thesis Fig 3.21)"},
      {"coordination_cf", "-", "2 C_cf / N"},
      {"coordination_ff", "-", "2 C_ff / N"},
      {"contact_anisotropy_alpha", "-", "alpha_c of the contact normals (thesis Eq 3.3)"},
      {"force_anisotropy_alpha", "-", "alpha_n of the normal forces (thesis Eq 3.3)"},
      {"force_anisotropy_beta", "deg", "beta_n, 0 along z (thesis Eq 3.4)"},
      {"mean_cf_force", "N", "mean normal force of the coarse-fine contacts (thesis Fig 3.15)"},
      {"mean_ff_force", "N", "mean normal force of the fine-fine contacts"},
      {"intergranular_void_ratio", "-", "e_c (thesis Eq 4.2)"},
      {"interfine_void_ratio", "-", "e_f (thesis Eq 4.3)"},
      {"layer_void_ratio_1", "-", "e of layer 1 of 4 along z, from the bottom (thesis Fig 3.10)"},
      {"layer_void_ratio_2", "-", "e of layer 2"},
      {"layer_void_ratio_3", "-", "e of layer 3"},
      {"layer_void_ratio_4", "-", "e of layer 4, next to the sieve"},
  };
  return specs;
}

// One row of the series; what a phase does not measure stays NaN.
struct Row {
  int phase = 0;
  double ufr = NAN, ke = NAN, axial = NAN, volumetric = NAN;
  double gradient = NAN, mass_loss = NAN, superficial = NAN, permeability = NAN, surface = NAN, drag = NAN;
};

class DemRun {
 public:
  DemRun(const DemScene& scene, const DemRunOptions& options, std::ostream& out)
      : scene_(scene),
        out_(out),
        file_(options.run_file.empty() ? scene.run_file : options.run_file),
        preparation_(preparation_settings(scene)),
        system_(initial_system(scene)),
        writer_(open_writer(options.resume)),
        vtk_(std::filesystem::path(file_).replace_extension(".vtk"), scene.name, 0.0),
        progress_style_(options.progress),
        gradient_(options.gradient) {
    if (writer_.checkpoint()) resume_from(*writer_.checkpoint());
  }

  void run() {
    if (phase_ < test_phase) {
      if (phase_ == 0) {
        out_ << "grains       " << system_.particles().size() << " dispersed (fidelity " << scene_.fidelity << ")"
             << std::endl;  // before hours of work
        phase_ = 1;
        phase_start_s_ = system_.time_s();
      }
      prepare_sample(
          system_, preparation_, static_cast<PreparationStage>(phase_),
          [&](PreparationStage stage, const EquilibriumCheck& check) { observe_stage(stage, check); }, phase_start_s_,
          settling_);
      system_.set_sphere_friction(scene_.friction);  // the test's
      write_analysis(writer_, "prepared_", system_);
      writer_.write_summary("prepared_time", system_.time_s(), "s", "simulated time at the end of the preparation");
      writer_.write_summary("fidelity", static_cast<double>(scene_.fidelity), "-",
                            "the run's coarse grains over the scene's sample.coarse_grains");
      writer_.write_summary("seed", static_cast<double>(scene_.seed), "-", "of the grain dispersal");
      writer_.write_summary("settling_window", scene_.settling_window_s, "s",
                            "the gravity balance's settling window (preparation.settling_window or --settling-window)");
      writer_.write_summary("preparation_friction", scene_.preparation_friction, "-",
                            "grain-grain friction of the preparation stages (the test's: material.friction)");
      char line[200];
      std::snprintf(line, sizeof line, "prepared     e = %.4f, stresses (x, y, z) = (%.2f, %.2f, %.2f) kPa at t = %.4f s\n",
                    cuboid_void_ratio(system_), cuboid_stress_Pa(system_.walls()).x() / 1e3,
                    cuboid_stress_Pa(system_.walls()).y() / 1e3, cuboid_stress_Pa(system_.walls()).z() / 1e3,
                    system_.time_s());
      out_ << line << std::flush;
      phase_ = scene_.test == DemScene::Test::none ? done_phase : test_phase;
      phase_start_s_ = system_.time_s();
      reference_ = triaxial_reference(system_);
      erosion_reference_ = erosion_reference(system_);
      commit();
    }
    if (phase_ == test_phase && scene_.test == DemScene::Test::drained_triaxial) run_triaxial();
    if (phase_ == test_phase && scene_.test == DemScene::Test::suffusion) run_suffusion();
    writer_.close();
    out_ << "run file     " << file_ << "\nparaview     " << vtk_.collection_file().string() << '\n';
  }

 private:
  RunWriter open_writer(bool resume) {
    const RunInfo info{"dem_ref", std::string(SUFFUSION_VERSION) + " DEM (Hertz-Mindlin, rolling resistance)",
                       scene_.name, scene_.scene_toml, scene_.seed, scene_.threads};
    if (resume) return RunWriter(file_, info, dem_series(), RunWriter::ResumeAtCheckpoint{});
    RunWriterOptions options;
    options.overwrite = true;
    return RunWriter(file_, info, dem_series(), options);
  }

  // The run's own arrays in its checkpoint, beside the system's (system_checkpoint.hpp); the
  // phase numbering is checked before them.
  static const detail::Fields<DemRun>& run_fields() {
    using Reals = std::vector<double>;
    using Integers = std::vector<std::int64_t>;
    using Real = detail::Field<DemRun, double>;
    using Integer = detail::Field<DemRun, std::int64_t>;
    const auto values = [](std::size_t n) { return detail::fixed<DemRun>(n); };
    static const detail::Fields<DemRun> fields{
        Integer{"run.phase", [](const DemRun& r) { return Integers{r.phase_}; },
                [](DemRun& r, const Integers& v) { r.phase_ = static_cast<int>(v[0]); }, values(1), "one value"},
        Real{"run.phase_start_s", [](const DemRun& r) { return Reals{r.phase_start_s_}; },
             [](DemRun& r, const Reals& v) { r.phase_start_s_ = v[0]; }, values(1), "one value"},
        Real{"run.triaxial_reference",
             [](const DemRun& r) {
               return Reals{r.reference_.initial_height_m, r.reference_.initial_volume_m3, r.reference_.start_time_s};
             },
             [](DemRun& r, const Reals& v) { r.reference_ = {v[0], v[1], v[2]}; }, values(3),
             "initial height, initial volume, start time"},
        Real{"run.triaxial_peak",
             [](const DemRun& r) {
               return Reals{r.peak_.deviatoric_stress_Pa, r.peak_.axial_strain, r.peak_.mean_stress_Pa,
                            r.next_snapshot_at_};
             },
             [](DemRun& r, const Reals& v) {
               r.peak_.deviatoric_stress_Pa = v[0];
               r.peak_.axial_strain = v[1];
               r.peak_.mean_stress_Pa = v[2];
               r.next_snapshot_at_ = v[3];
             },
             values(4), "peak q, its eps_a and p', the next snapshot's progress"},
        Real{"run.erosion_reference",
             [](const DemRun& r) {
               const ErosionReference& e = r.erosion_reference_;
               return Reals{e.start_time_s, e.fines_mass_kg, e.solids_mass_kg, static_cast<double>(e.passed_before)};
             },
             [](DemRun& r, const Reals& v) {
               r.erosion_reference_ = {v[0], v[1], v[2], static_cast<std::size_t>(v[3])};
             },
             values(4), "start time, fines mass, solids mass, grains passed before"},
        Integer{"run.test_started", [](const DemRun& r) { return Integers{r.test_started_ ? 1 : 0}; },
                [](DemRun& r, const Integers& v) { r.test_started_ = v[0] != 0; }, values(1), "one value"},
        Real{"run.settling",
             [](const DemRun& r) {
               return Reals{r.settling_.sampled_at_s, r.settling_.coordination, r.settling_.relative_change};
             },
             [](DemRun& r, const Reals& v) { r.settling_ = {v[0], v[1], v[2]}; }, values(3),
             "sampled at, coordination, relative change",
             true},  // absent before the settling criterion
    };
    return fields;
  }

  void resume_from(const Checkpoint& checkpoint) {
    const auto numbering = checkpoint.integers.find("run.phase_numbering");
    if (numbering == checkpoint.integers.end() || numbering->second.at(0) != phase_numbering) {
      throw SceneInputError("run file " + file_ +
                     ": its checkpoint numbers the run's phases otherwise (written before the preparation had "
                     "its loading stage); run the scene afresh, without --resume");
    }
    detail::load_fields(run_fields(), checkpoint, *this, "DEM run checkpoint");
    // The friction of the checkpoint's phase, so that restore() checks it against the scene.
    system_.set_sphere_friction(phase_ < test_phase ? scene_.preparation_friction : scene_.friction);
    restore(system_, checkpoint);
    resumed_row_pending_ = test_started_;
    out_ << "resumed      at t = " << system_.time_s() << " s, phase " << phase_ << '\n';
  }

  void commit() {
    Checkpoint c = checkpoint(system_);
    c.integers["run.phase_numbering"] = {phase_numbering};
    detail::save_fields(run_fields(), *this, c);
    writer_.commit(std::move(c));
    last_commit_ = std::chrono::steady_clock::now();
  }

  // After a row of the test: a ParaView snapshot each `snapshot_step` of its progress (axial
  // strain or test time), and a checkpoint when one is due.
  void snapshot_and_commit(double progress, double snapshot_step) {
    if (progress >= next_snapshot_at_) {
      vtk_.add(system_);
      next_snapshot_at_ = (std::floor(progress / snapshot_step) + 1.0) * snapshot_step;
    }
    if (commit_due()) commit();
  }

  // The end of the test: the analysis of the final sample, its snapshot, the last commit.
  void finish_test() {
    write_analysis(writer_, "final_", system_);
    vtk_.add(system_);
    phase_ = done_phase;
    commit();
  }

  bool commit_due() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_commit_).count() >=
           scene_.checkpoint_interval_s;
  }

  void append(const Row& r) {
    const Eigen::Vector3d stress = cuboid_stress_Pa(system_.walls());
    const double radial = 0.5 * (stress.x() + stress.y());
    const std::vector<double> row{static_cast<double>(r.phase),
                                  stress.x(),
                                  stress.y(),
                                  stress.z(),
                                  cuboid_void_ratio(system_),
                                  std::isnan(r.ufr) ? unbalanced_force_ratio(system_) : r.ufr,
                                  r.ke,
                                  mean_coordination(system_),
                                  r.axial,
                                  r.volumetric,
                                  (stress.z() + 2.0 * radial) / 3.0,
                                  stress.z() - radial,
                                  r.gradient,
                                  r.mass_loss,
                                  r.superficial,
                                  r.permeability,
                                  r.surface,
                                  r.drag};
    std::vector<double> full = row;
    const std::vector<double> micro =
        r.phase == test_phase ? microstructure(system_) : std::vector<double>(microstructure_columns, NAN);
    full.insert(full.end(), micro.begin(), micro.end());
    writer_.append(system_.time_s(), full);
  }

  // The first observation of a test resumed inside it is the checkpoint's own row, already in
  // the file; false for it.
  bool new_test_row() {
    if (resumed_row_pending_) {
      resumed_row_pending_ = false;
      return false;
    }
    test_started_ = true;
    return true;
  }

  // A stage's checks are its rows. A check that ends a stage (but the last, whose commit
  // follows the analysis) commits with the next stage's start, so that a resumed run goes on
  // exactly as an uninterrupted one.
  void observe_stage(PreparationStage stage, const EquilibriumCheck& check) {
    Row row;
    row.phase = static_cast<int>(stage);
    row.ufr = check.unbalanced_force_ratio;
    row.ke = check.kinetic_energy_ratio;
    append(row);
    settling_ = check.settling;
    if (check.met()) {
      vtk_.add(system_);
      settling_ = {};  // the next stage samples its own
      const std::vector<PreparationStage> stages = preparation_stages(preparation_);
      const auto next = std::find(stages.begin(), stages.end(), stage) + 1;
      if (next < stages.end()) {
        phase_ = static_cast<int>(*next);
        phase_start_s_ = system_.time_s();
        commit();
      }
    } else if (commit_due()) {
      commit();
    }
    if (progress_style_ != ProgressStyle::quiet && (check.met() || report_due())) {
      char settling[80] = "";
      if (stage == PreparationStage::gravity_balance && preparation_.gravity_balance_settling_window_s > 0.0) {
        if (std::isnan(check.settling.relative_change)) {
          std::snprintf(settling, sizeof settling, ", Z %.3f (first settling window under way)", check.coordination);
        } else {
          std::snprintf(settling, sizeof settling, ", Z %.3f (%.2g %% over the last window)", check.coordination,
                        100.0 * check.settling.relative_change);
        }
      }
      char line[320];
      std::snprintf(line, sizeof line,
                    "%-15s t = %.4f s: stresses (%.2f, %.2f, %.2f) kPa, UFR %.3g, KE ratio %.3g%s%s\n",
                    stage_name(stage), system_.time_s(), check.stress_Pa.x() / 1e3, check.stress_Pa.y() / 1e3,
                    check.stress_Pa.z() / 1e3, check.unbalanced_force_ratio, check.kinetic_energy_ratio, settling,
                    check.met() ? " (reached)" : "");
      std::fputs(line, stderr);
    }
  }

  void run_triaxial() {
    const TriaxialSettings settings = triaxial_settings(scene_);
    const double snapshot_strain = scene_.snapshots > 0 ? settings.final_axial_strain / static_cast<double>(scene_.snapshots)
                                                        : INFINITY;
    const TriaxialState last = run_triaxial_test(system_, settings, reference_, [&](const TriaxialState& s) {
      if (!new_test_row()) return;
      Row row;
      row.phase = test_phase;
      row.axial = s.axial_strain;
      row.volumetric = s.volumetric_strain;
      append(row);
      if (s.deviatoric_stress_Pa > peak_.deviatoric_stress_Pa) peak_ = s;
      snapshot_and_commit(s.axial_strain, snapshot_strain);
      if (progress_style_ != ProgressStyle::quiet && report_due()) {
        std::fprintf(stderr, "triaxial        eps_a = %.4f, q = %.2f kPa, p' = %.2f kPa, eps_v = %.4f\n", s.axial_strain,
                     s.deviatoric_stress_Pa / 1e3, s.mean_stress_Pa / 1e3, s.volumetric_strain);
      }
    });
    writer_.write_summary("peak_deviatoric_stress", peak_.deviatoric_stress_Pa, "Pa", "largest q of the triaxial test");
    writer_.write_summary("peak_axial_strain", peak_.axial_strain, "-", "eps_a at the largest q");
    writer_.write_summary("peak_stress_ratio", peak_.deviatoric_stress_Pa / peak_.mean_stress_Pa, "-", "q/p' at the largest q");
    writer_.write_summary("final_stress_ratio", last.deviatoric_stress_Pa / last.mean_stress_Pa, "-", "q/p' at the end");
    writer_.write_summary("final_volumetric_strain", last.volumetric_strain, "-", "eps_v at the end");
    finish_test();
    char line[200];
    std::snprintf(line, sizeof line, "triaxial     peak q = %.2f kPa at eps_a = %.4f (q/p' = %.3f); end q/p' = %.3f, eps_v = %.4f\n",
                  peak_.deviatoric_stress_Pa / 1e3, peak_.axial_strain, peak_.deviatoric_stress_Pa / peak_.mean_stress_Pa,
                  last.deviatoric_stress_Pa / last.mean_stress_Pa, last.volumetric_strain);
    out_ << line;
  }

  void run_suffusion() {
    ErosionSettings settings = erosion_settings(scene_);
    settings.gradient = gradient_;
    const double snapshot_time =
        scene_.snapshots > 0 ? settings.duration_s / static_cast<double>(scene_.snapshots) : INFINITY;
    const auto wall_start = std::chrono::steady_clock::now();
    const double simulated_start_s = system_.time_s();
    const ErosionState last = run_seepage_erosion(system_, settings, erosion_reference_, [&](const ErosionState& e) {
      if (!new_test_row()) return;
      Row row;
      row.phase = test_phase;
      row.gradient = e.gradient;
      row.mass_loss = e.mass_loss_ratio;
      row.superficial = e.superficial_velocity_m_s;
      row.permeability = e.permeability_m_s;
      row.surface = e.surface_velocity_m_s;
      row.drag = e.mean_fines_drag_N;
      append(row);
      snapshot_and_commit(e.time_s, snapshot_time);
      if (progress_style_ != ProgressStyle::quiet && report_due()) {
        std::fprintf(stderr, "suffusion       t = %.4f s of %.4g: i = %.3f, mass loss %.4f, k = %.3g m/s\n", e.time_s,
                     settings.duration_s, e.gradient, e.mass_loss_ratio, e.permeability_m_s);
      }
    });
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    writer_.write_summary("erosion_wall_time_per_simulated_time", wall_s / (system_.time_s() - simulated_start_s), "s/s",
                          "wall time of the erosion stage over its simulated time (this run's part if resumed)");
    writer_.write_summary("erosion_fluid_wall_time_share", last.fluid_wall_s / wall_s, "-",
                          "share of the erosion stage's wall time spent in the fluid model and its forces");
    const ErosionSeries series = erosion_series();
    writer_.write_summary("final_mass_loss_ratio", last.mass_loss_ratio, "-", "eroded fines mass / initial fines mass");
    writer_.write_summary("eroded_fines", last.eroded_fines, "-", "fine grains that passed the sieve");
    writer_.write_summary("critical_time", critical_time_s(series), "s",
                          "from when the fines' surface velocity stays positive and fines are lost (thesis §3.3.3)");
    writer_.write_summary("critical_gradient", critical_gradient(series), "-", "i at the critical time");
    writer_.write_summary("erosion_constant", erosion_constant_1_m(series), "1/m",
                          "lambda_e by inverse analysis, thesis Eq 4.6 (f_c_inf: the final fines content)");
    finish_test();
    char line[200];
    std::snprintf(line, sizeof line, "suffusion    final mass loss %.4f (%g fines); critical gradient %.3f at %.4g s\n",
                  last.mass_loss_ratio, last.eroded_fines, critical_gradient(series), critical_time_s(series));
    out_ << line;
  }

  // The suffusion test's rows of the series, with what Eq 4.6 needs.
  ErosionSeries erosion_series() const {
    ErosionSeries e;
    const std::vector<double>& phase = writer_.values("phase");
    const std::vector<double>& time = writer_.values("t");
    const std::vector<double>& losses = writer_.values("mass_loss_ratio");
    const std::vector<double>& void_ratios = writer_.values("void_ratio");
    const std::vector<double>& gradients = writer_.values("hydraulic_gradient");
    const std::vector<double>& surface = writer_.values("surface_velocity");
    const std::vector<double>& superficial = writer_.values("superficial_velocity");
    const double f0 = erosion_reference_.fines_mass_kg / erosion_reference_.solids_mass_kg;
    for (std::size_t k = 0; k < phase.size(); ++k) {
      if (phase[k] != test_phase) continue;
      const double loss = losses[k];
      const double void_ratio = void_ratios[k];
      e.time_s.push_back(time[k] - erosion_reference_.start_time_s);
      e.gradient.push_back(gradients[k]);
      e.mass_loss_ratio.push_back(loss);
      e.surface_velocity_m_s.push_back(surface[k]);
      e.superficial_velocity_m_s.push_back(superficial[k]);
      e.porosity.push_back(void_ratio / (1.0 + void_ratio));
      // From m_e (one grain density): the solids left are 1 - f0 m_e of the initial ones, so
      // f_c = f0 (1 - m_e) / (1 - f0 m_e), and the eroded fines' volume over the sample's
      // (1 + e) (1 - f0 m_e) V_s0 is f0 m_e / ((1 + e)(1 - f0 m_e)).
      e.fines_content.push_back(f0 * (1.0 - loss) / (1.0 - f0 * loss));
      e.eroded_fines_volume_per_volume.push_back(f0 * loss / ((1.0 + void_ratio) * (1.0 - f0 * loss)));
    }
    return e;
  }

  bool report_due() {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_report_).count() < 10.0) return false;
    last_report_ = now;
    return true;
  }

  const DemScene& scene_;
  std::ostream& out_;
  std::string file_;
  const PreparationSettings preparation_;
  DemSystem system_;
  RunWriter writer_;
  ParaViewSeries vtk_;
  ProgressStyle progress_style_;
  HydraulicGradientPath gradient_;  // of the suffusion test
  int phase_ = 0;                   // 0 not started, 1-4 preparation, 5 the test, 6 done
  double phase_start_s_ = 0.0;
  TriaxialReference reference_;
  double next_snapshot_at_ = 0.0;    // axial strain (triaxial) or test time (suffusion)
  TriaxialState peak_;               // of the triaxial test so far
  ErosionReference erosion_reference_;
  bool test_started_ = false;        // the test's first row is written
  bool resumed_row_pending_ = false; // resumed inside it: its first observation is the checkpoint's row
  Settling settling_;                // of the preparation stage under way, as its last check left it
  std::chrono::steady_clock::time_point last_commit_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_report_ = std::chrono::steady_clock::now();
};

}  // namespace

void run_dem_scene(const DemScene& scene, const DemRunOptions& options, std::ostream& out) {
  DemRun(scene, options, out).run();
}

}  // namespace suffusion::dem
