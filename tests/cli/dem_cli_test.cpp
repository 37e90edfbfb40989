// `suffusion dem` end to end on the small RVE scenes (configs/scenes/dem/rve-small.toml,
// configs/scenes/rve/suffusion-small.toml): the run file holds every phase, the analysis and a
// ParaView series; a run killed twice (in the gravity balance while its fines settle, and in the
// triaxial test) and resumed
// with --resume ends with a run file whose series and summary are bit-identical to an
// uninterrupted run's; the suffusion test erodes fines only and loses no grain.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "cli_process.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/predictor/gradient_schedule.hpp"
#include "temp_dir.hpp"

namespace suffusion {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t occurrences(const std::string& text, const std::string& pattern) {
  std::size_t n = 0;
  for (std::size_t at = text.find(pattern); at != std::string::npos; at = text.find(pattern, at + 1)) ++n;
  return n;
}

// The shipped scene with checkpoints every 0.2 s of wall-clock time, prepared with a lower
// grain friction than its test's (a resumed preparation must take the stages' friction).
std::filesystem::path scene_with_frequent_checkpoints(const testing::TempDir& dir) {
  std::string scene = file_text("configs/scenes/dem/rve-small.toml");
  const std::string output = "[output]\n";
  scene.insert(scene.find(output) + output.size(), "checkpoint_interval = 0.2\n");
  scene += "\n[preparation]\nfriction = 0.2\n";
  const auto file = dir / "rve.toml";
  std::ofstream(file) << scene;
  return file;
}

// A short suffusion test on the small RVE of suffusion-small.toml (40 coarse grains, fines of
// 0.60-0.66 mm, 50 kPa), its [erosion] table completed by `erosion` (schedule, duration, model).
void write_short_suffusion_scene(const std::filesystem::path& file, const std::string& name, const std::string& erosion) {
  std::ofstream(file) << "kind = \"dem\"\nname = \"" << name << "\"\n[sample]\ncoarse_grains = 40\n"
                      << "fine_diameter_min = 0.60\nfine_diameter_max = 0.66\n[time]\nstep = 1e-6\n"
                      << "[stress]\naxial = 50\nradial = 50\n[test]\ntype = \"suffusion\"\n[erosion]\n" << erosion
                      << "sieve_opening = 1.65\nsieve_bar = 0.66\ndem_steps_per_fluid_step = 50\n"
                      << "[output]\ninterval = 5\nsnapshots = 0\n";
}

pid_t start(const std::vector<std::string>& arguments, const testing::Launch& launch = {}) {
  return testing::start_process(SUFFUSION_CLI, arguments, launch);
}
using testing::kill_when;
using testing::wait_for;

TEST(DemCli, KilledTwiceAndResumedEqualsAnUninterruptedRun) {
  testing::TempDir dir;
  const std::string scene = scene_with_frequent_checkpoints(dir).string();
  const std::string whole = (dir / "whole.h5").string();
  const std::string resumed = (dir / "resumed.h5").string();
  ASSERT_EQ(wait_for(start({"dem", scene, "--out", whole})), 0);

  const auto phase = [](const Checkpoint& c) { return c.integers.at("run.phase").at(0); };
  const pid_t first = start({"dem", scene, "--out", resumed});
  // Inside the gravity balance, a settling window judged: the resumed stage must carry it on.
  ASSERT_TRUE(kill_when(first, resumed, [&](const Checkpoint& c) {
    return phase(c) == 4 && !std::isnan(c.reals.at("run.settling").at(2));
  }));
  const pid_t second = start({"dem", scene, "--out", resumed, "--resume"});
  ASSERT_TRUE(kill_when(second, resumed, [&](const Checkpoint& c) {
    return phase(c) == 5 && c.integers.at("run.test_started").at(0) == 1;
  }));
  ASSERT_EQ(wait_for(start({"dem", scene, "--out", resumed, "--resume"})), 0);

  const RunReader a(whole), b(resumed);
  ASSERT_TRUE(a.complete());
  ASSERT_TRUE(b.complete());
  ASSERT_EQ(a.series_names(), b.series_names());
  for (const std::string& name : a.series_names()) {
    const std::vector<double> x = a.series(name).values, y = b.series(name).values;
    ASSERT_EQ(x.size(), y.size()) << name;
    for (std::size_t k = 0; k < x.size(); ++k) {
      // Bitwise, NaN included.
      ASSERT_EQ(std::memcmp(&x[k], &y[k], sizeof(double)), 0) << name << " row " << k << ": " << x[k] << " vs " << y[k];
    }
  }
  const std::vector<SummaryValue> sa = a.summary(), sb = b.summary();
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_EQ(sa[k].name, sb[k].name);
    EXPECT_EQ(sa[k].value, sb[k].value) << sa[k].name;
  }
}

// A checkpoint of the numbering before the loading stage (no run.phase_numbering; the test was
// phase 4 then) is refused by --resume as bad input (exit 2), not resumed as another phase.
TEST(DemCli, ACheckpointOfTheEarlierPhaseNumberingIsRefused) {
  testing::TempDir dir;
  const std::string scene = scene_with_frequent_checkpoints(dir).string();
  const auto file = dir / "earlier.h5";
  ASSERT_TRUE(kill_when(start({"dem", scene, "--out", file.string()}), file, [](const Checkpoint&) { return true; }));
  {
    std::vector<SeriesSpec> series;
    for (const std::string& name : RunReader(file).series_names()) {
      if (name != "t") series.push_back({name, "-", name});
    }
    RunInfo info;
    info.solver = "dem_ref";
    RunWriter writer(file, info, series, RunWriter::ResumeAtCheckpoint{});
    Checkpoint earlier = *writer.checkpoint();
    ASSERT_EQ(earlier.integers.erase("run.phase_numbering"), 1u);
    writer.commit(std::move(earlier));
  }  // left incomplete, as a killed run
  EXPECT_EQ(wait_for(start({"dem", scene, "--out", file.string(), "--resume"})), 2);
  EXPECT_FALSE(RunReader(file).complete());
}

TEST(DemCli, RunFileHoldsEveryPhaseTheAnalysisAndParaViewSeries) {
  testing::TempDir dir;
  const auto file = dir / "rve.h5";
  ASSERT_EQ(wait_for(start({"dem", "configs/scenes/dem/rve-small.toml", "--out", file.string()})), 0);
  const RunReader run(file);
  EXPECT_EQ(run.text_attribute("solver"), "dem_ref");
  const std::vector<double> phases = run.series("phase").values;
  for (const double p : {1.0, 2.0, 3.0, 4.0, 5.0}) {
    EXPECT_NE(std::find(phases.begin(), phases.end(), p), phases.end()) << "phase " << p;
  }
  std::map<std::string, double> summary;
  for (const SummaryValue& v : run.summary()) summary[v.name] = v.value;
  // In equilibrium the stress of the contacts equals the walls' (static balance of every grain).
  for (const char* axis : {"x", "y", "z"}) {
    const double walls = summary.at(std::string("prepared_wall_stress_") + axis);
    EXPECT_NEAR(summary.at(std::string("prepared_contact_stress_") + axis + axis), walls, 0.01 * walls) << axis;
  }
  EXPECT_NEAR(summary.at("prepared_wall_stress_z"), 75e3, 0.02 * 75e3);
  EXPECT_NEAR(summary.at("prepared_wall_stress_x"), 50e3, 0.02 * 50e3);
  EXPECT_NEAR(summary.at("prepared_fines_content"), 0.25, 0.01);
  EXPECT_GT(summary.at("peak_deviatoric_stress"), 25e3);
  const std::string pvd = file_text(dir / "rve.vtk" / "rve-small.pvd");
  EXPECT_NE(pvd.find("<DataSet timestep="), std::string::npos) << pvd;
}

// The small suffusion scene (configs/scenes/rve/suffusion-small.toml): only fines pass the
// sieve and every grain is accounted for (remaining + eroded = prepared, exactly), the mass
// loss never falls, erosion opens the sample (e rises), the walls hold the axial stress (on
// average within 1 %, each row within 5 %: the servos take a moment to settle after the sieve
// replaces the top plate), and the critical gradient of the thesis rule is the schedule's at the
// critical time, inside the band the seeds span.
TEST(DemCli, SuffusionTestErodesOnlyFinesAndKeepsEveryGrain) {
  testing::TempDir dir;
  const auto file = dir / "s.h5";
  ASSERT_EQ(wait_for(start({"dem", "configs/scenes/rve/suffusion-small.toml", "--out", file.string()})), 0);
  const RunReader run(file);
  std::map<std::string, double> summary;
  for (const SummaryValue& v : run.summary()) summary[v.name] = v.value;
  EXPECT_GT(summary.at("eroded_fines"), 0.0);
  EXPECT_EQ(summary.at("final_grains") + summary.at("eroded_fines"), summary.at("prepared_grains"));
  const std::vector<double> phase = run.series("phase").values, loss = run.series("mass_loss_ratio").values,
                            e = run.series("void_ratio").values, k = run.series("permeability").values,
                            sz = run.series("stress_z").values;
  std::size_t first = phase.size(), last = 0;
  double sz_sum = 0.0;
  std::size_t rows = 0;
  for (std::size_t r = 0; r < phase.size(); ++r) {
    if (phase[r] != 5.0) continue;  // the test's rows
    first = std::min(first, r);
    if (r > first) {
      EXPECT_GE(loss[r], loss[r - 1]) << "row " << r;
    }
    EXPECT_NEAR(sz[r], 50e3, 0.05 * 50e3) << "row " << r;
    sz_sum += sz[r];
    ++rows;
    last = r;
  }
  ASSERT_LT(first, last);
  EXPECT_NEAR(sz_sum / static_cast<double>(rows), 50e3, 0.01 * 50e3);
  EXPECT_NEAR(summary.at("final_mass_loss_ratio"), loss[last], 1e-15);
  EXPECT_GT(e[last], e[first]);
  EXPECT_GT(k[last], 0.0);  // k = q / (A i) falls with i here: the Forchheimer drag grows with Re_p
  // The critical gradient is the schedule's at the critical time, within the test's 0.3 s. At
  // this fidelity it is bimodal over samples (seeds 1-9: 0.60, 0.64, 0.68, 0.71, 0.77, 0.80 and
  // 3.8, 7.1, 10; docs/cfd.md), seed 1 at 0.60: accepted from 0.5 (the lowest measured less half
  // the low mode's spread) to 10, the schedule's last level, where the high mode reaches.
  const double critical_time = summary.at("critical_time");
  EXPECT_GT(critical_time, 0.0);
  EXPECT_LE(critical_time, 0.3);
  const double critical = summary.at("critical_gradient");
  EXPECT_NEAR(critical, GradientSchedule::cfd_dem_staged(0.01).at(critical_time), 1e-12);
  EXPECT_GE(critical, 0.5);
  EXPECT_LE(critical, 10.0);
  EXPECT_GT(summary.at("erosion_constant"), 0.0);
}

// The same test with the Navier-Stokes fluid, shortened to 0.05 s of erosion: it runs, the fluid
// flows upward through the sample, and every grain is accounted for.
TEST(DemCli, SuffusionTestRunsWithTheNavierStokesFluid) {
  testing::TempDir dir;
  write_short_suffusion_scene(dir / "ns.toml", "ns", "fluid_model = \"navier_stokes\"\nstage_duration = 0.01\nduration = 0.05\n");
  const auto file = dir / "ns.h5";
  ASSERT_EQ(wait_for(start({"dem", (dir / "ns.toml").string(), "--out", file.string()})), 0);
  const RunReader run(file);
  std::map<std::string, double> summary;
  for (const SummaryValue& v : run.summary()) summary[v.name] = v.value;
  EXPECT_EQ(summary.at("final_grains") + summary.at("eroded_fines"), summary.at("prepared_grains"));
  const std::vector<double> phase = run.series("phase").values, q = run.series("superficial_velocity").values;
  ASSERT_EQ(phase.back(), 5.0);  // the test
  EXPECT_GT(q.back(), 0.0);
  EXPECT_GT(summary.at("erosion_wall_time_per_simulated_time"), 0.0);
}

// Thesis §6.2.2: mass loss rises with the hydraulic gradient. Table 6.2 cases 1, 3 and 5
// (i = 2, 4 and 12 at p = 50 kPa, eta = 0) share the preparation, so one seed tests the same
// sample under the three gradients. On each of two samples the loss rises from i = 2 to 4 to 12,
// and the loss at i = 12 exceeds 1.2 times that at i = 2 (measured 1.69 and 1.92 times). The
// thesis' levelling off at high gradients is not asserted: with the fines settled before the
// flow, the rise per unit gradient from 4 to 12 is 1.7 and 1.5 times that from 2 to 4 on these
// two samples (docs/cfd.md, "The thesis' trends"); the stress trends are within the scatter of
// the paired differences at this fidelity: `suffusion report trends` measures them over seeds.
TEST(DemCli, MassLossRisesWithTheGradientOnTheSameSample) {
  testing::TempDir dir;
  auto summary = [](const std::filesystem::path& file) {
    std::map<std::string, double> values;
    for (const SummaryValue& v : RunReader(file).summary()) values[v.name] = v.value;
    return values;
  };
  for (const char* seed : {"1", "2"}) {
    std::map<int, std::map<std::string, double>> at;  // by gradient
    std::vector<std::tuple<int, std::filesystem::path, pid_t>> runs;
    for (const auto& [gradient, scene] : {std::pair{2, "01"}, std::pair{4, "03"}, std::pair{12, "05"}}) {
      const auto file = dir / ("i" + std::to_string(gradient) + "-" + seed + ".h5");
      runs.emplace_back(gradient, file,
                        start({"dem", "configs/scenes/rve/hk-table6-2-" + std::string(scene) + ".toml", "--seed",
                               seed, "--out", file.string()}));
    }
    for (const auto& [gradient, file, pid] : runs) {
      ASSERT_EQ(wait_for(pid), 0) << "i = " << gradient << ", seed " << seed;
      at[gradient] = summary(file);
    }
    EXPECT_EQ(at[2].at("prepared_void_ratio"), at[12].at("prepared_void_ratio")) << "the same sample, seed " << seed;
    EXPECT_EQ(at[4].at("prepared_void_ratio"), at[12].at("prepared_void_ratio")) << "the same sample, seed " << seed;
    const double loss_2 = at[2].at("final_mass_loss_ratio"), loss_4 = at[4].at("final_mass_loss_ratio"),
                 loss_12 = at[12].at("final_mass_loss_ratio");
    EXPECT_GT(loss_4, loss_2) << "seed " << seed;
    EXPECT_GT(loss_12, loss_4) << "seed " << seed;
    EXPECT_GT(loss_12, 1.2 * loss_2) << "seed " << seed;
  }
}

// The paired design of `report trends`: the shipped scenes of one trend are consolidated to the
// same isotropic stress (T1 and T4 to sigma_r = 50 kPa, at both size ratios; Table 6.2 cases 3
// and 11 to 50 kPa), so one seed gives both the same sample up to the loading stage. Prepared
// without their suffusion test: every series row up to the end of the consolidation is bit for
// bit the same, and only the anisotropic scene has a loading stage, which ends on its own stresses
// (the gravity balance after it left out).
TEST(DemCli, TheScenesOfATrendShareTheirSampleUpToTheLoading) {
  testing::TempDir dir;
  const auto stem = [](std::string scene) {  // distinct for the two size ratios
    std::replace(scene.begin(), scene.end(), '/', '-');
    return scene;
  };
  const auto prepared_only = [&](const std::string& scene) {
    std::string toml = file_text("configs/scenes/rve/" + scene + ".toml");
    const std::string suffusion = "type = \"suffusion\"";
    toml.replace(toml.find(suffusion), suffusion.size(), "type = \"none\"");
    toml += "\n[preparation]\ngravity = 0\n";  // no gravity balance: it follows the loading, and settling takes long
    const auto file = dir / (stem(scene) + ".toml");
    std::ofstream(file) << toml;
    return file.string();
  };
  const auto run_file = [&](const std::string& scene) { return dir / (stem(scene) + ".h5"); };
  for (const auto& [isotropic, anisotropic, axial_kPa] :
       {std::tuple{"t1-d0-cp50", "t4-d3-cp50-1", 37.5}, std::tuple{"hk-table6-2-03", "hk-table6-2-11", 75.0},
        std::tuple{"size-ratio-6/t1-d0-cp50", "size-ratio-6/t4-d3-cp50-1", 37.5}}) {
    const auto a_file = run_file(isotropic), b_file = run_file(anisotropic);
    const pid_t a = start({"dem", prepared_only(isotropic), "--out", a_file.string()});
    const pid_t b = start({"dem", prepared_only(anisotropic), "--out", b_file.string()});
    ASSERT_EQ(wait_for(a), 0) << isotropic;
    ASSERT_EQ(wait_for(b), 0) << anisotropic;
    const RunReader iso(a_file), aniso(b_file);
    const std::vector<double> phase_iso = iso.series("phase").values, phase_aniso = aniso.series("phase").values;
    std::size_t shared = 0;  // rows of precompression and consolidation
    while (shared < phase_iso.size() && phase_iso[shared] <= 2.0) ++shared;
    ASSERT_GT(shared, 2u);
    ASSERT_GT(phase_aniso.size(), shared);
    EXPECT_EQ(std::count(phase_iso.begin(), phase_iso.end(), 3.0), 0) << isotropic << " has no loading stage";
    EXPECT_EQ(phase_aniso[shared], 3.0) << anisotropic << ": the loading stage follows the consolidation";
    for (const char* name : {"t", "stress_x", "stress_y", "stress_z", "void_ratio", "coordination_number"}) {
      const std::vector<double> x = iso.series(name).values, y = aniso.series(name).values;
      for (std::size_t r = 0; r < shared; ++r) ASSERT_EQ(x[r], y[r]) << name << " row " << r << ", " << anisotropic;
    }
    std::map<std::string, double> summary;
    for (const SummaryValue& v : aniso.summary()) summary[v.name] = v.value;
    EXPECT_NEAR(summary.at("prepared_wall_stress_z"), axial_kPa * 1e3, 0.02 * axial_kPa * 1e3) << anisotropic;
  }
}

// `report trends --trend KEY` runs only the scenes of the trends named (here T1 and T11 for the
// critical gradient) and names its files by them and by the starts; `--starts 2` runs each seed's
// sample with its gravity balance ended at 0.9 and 1.1 times the scenes' settling window of
// 0.05 s (each run file's summary records the window it ran); and `--check` exits 1 when a trend
// does not hold: on one seed no trend has a verdict; `--resume` then reports from the same run files.
// An unknown trend is refused with the list of the known ones (exit 2). The command reads the
// scenes from configs/ and writes its run files to runs/trends/ below its working directory: it
// runs in a temporary folder that links the repository's configs/.
TEST(DemCli, ReportTrendsRunsOnlyTheNamedTrendsScenesAndChecksTheirVerdicts) {
  testing::TempDir dir;
  std::filesystem::create_directory_symlink(std::filesystem::current_path() / "configs", dir / "configs");
  const testing::Launch in_dir{{}, dir.path()};
  EXPECT_EQ(wait_for(start({"report", "trends", "--trend", "anisotropy", "--out-dir", dir.path().string()}, in_dir)), 2);
  EXPECT_EQ(wait_for(start({"report", "trends", "--trend", "critical-gradient", "--seeds", "1", "--starts", "2",
                            "--processes", "2", "--check", "--out-dir", dir.path().string()},
                           in_dir)),
            1);
  std::ifstream csv(dir / "trends-critical-gradient-starts2.csv");  // named by the trend, apart from a full report
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("scene,seed,settling_window_s,", 0), 0u) << header;
  std::vector<std::string> scenes;
  std::vector<double> windows_s;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string scene, seed, window_s;
    std::getline(fields, scene, ',');
    std::getline(fields, seed, ',');
    std::getline(fields, window_s, ',');
    scenes.push_back(scene);
    windows_s.push_back(std::stod(window_s));
  }
  EXPECT_EQ(scenes, (std::vector<std::string>{"t1-d0-cp50", "t1-d0-cp50", "t11-d0-cp150", "t11-d0-cp150"}));
  ASSERT_EQ(windows_s.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(windows_s[k], k % 2 == 0 ? 0.045 : 0.055, 1e-12) << k;
  const std::string md = file_text(dir / "trends-critical-gradient-starts2.md");
  EXPECT_NE(md.find("each from 2 starts (settling windows 0.9-1.1 times the scene's: 0.045-0.055 s)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| one seed: no verdict |"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "trends.md"));

  // --resume keeps the complete runs this build made: the report comes again from the same run
  // files, none rerun.
  const auto runs = dir / "runs" / "trends";
  std::map<std::filesystem::path, std::string> created;
  for (const char* scene : {"t1-d0-cp50", "t11-d0-cp150"}) {
    for (const char* window : {"0.045", "0.055"}) {
      const auto file = runs / (std::string(scene) + "-fidelity1-seed1-settling" + window + "s.h5");
      created[file] = RunReader(file).text_attribute("created_utc");
    }
  }
  const std::string report_csv = file_text(dir / "trends-critical-gradient-starts2.csv");
  EXPECT_EQ(wait_for(start({"report", "trends", "--trend", "critical-gradient", "--seeds", "1", "--starts", "2",
                            "--resume", "--out-dir", dir.path().string()},
                           in_dir)),
            0);
  for (const auto& [file, utc] : created) EXPECT_EQ(RunReader(file).text_attribute("created_utc"), utc) << file;
  EXPECT_EQ(file_text(dir / "trends-critical-gradient-starts2.csv"), report_csv);
  const std::string catalogue = file_text(runs / "trends-fidelity1.csv");
  // Every run kept with its exit status and summary, none run again.
  EXPECT_EQ(occurrences(catalogue, ",complete,kept,0,"), 4u) << catalogue;
  EXPECT_EQ(catalogue.find(",pool,"), std::string::npos) << "a run was rerun:\n" << catalogue;
}

// DIR/sweep.toml over two short suffusion scenes (short-a, short-b) at i = 4, two processes;
// returns its out_dir.
std::filesystem::path write_two_scene_sweep(const testing::TempDir& dir) {
  for (const char* name : {"short-a", "short-b"}) {
    write_short_suffusion_scene(dir / (std::string(name) + ".toml"), name,
                                "schedule = \"constant\"\ngradient = 4\nduration = 0.02\n");
  }
  const auto out = dir / "runs";
  std::ofstream(dir / "sweep.toml") << "kind = \"sweep\"\nname = \"short\"\nscenes = \"" << (dir / "short-*.toml").string()
                                    << "\"\nout_dir = \"" << out.string() << "\"\nprocesses = 2\n";
  return out;
}

// `train sweep`: two short suffusion scenes run as two processes, catalogued with their
// summaries; run again, the complete run files are kept and nothing reruns. The catalogue then
// feeds `train fit` and `train report`.
TEST(DemCli, TrainSweepCataloguesRunsForTheFitAndTheReport) {
  testing::TempDir dir;
  const auto out = write_two_scene_sweep(dir);
  ASSERT_EQ(wait_for(start({"train", "sweep", (dir / "sweep.toml").string()})), 0);
  std::ifstream catalogue(out / "short.csv");
  std::string header, line;
  std::getline(catalogue, header);
  EXPECT_EQ(header.rfind("scene_file,seed,fidelity,run_file,status", 0), 0u) << header;
  int rows = 0;
  while (std::getline(catalogue, line)) {
    ++rows;
    EXPECT_NE(line.find(",complete,pool,0,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 2);
  for (const char* run : {"short-a-fidelity1-seed1.h5", "short-b-fidelity1-seed1.h5"}) {
    EXPECT_EQ(RunReader(out / run).integer_attribute("complete"), 1) << run;
  }
  // Run again: both runs catalogued as kept (complete before the sweep), their files untouched.
  const auto before = std::filesystem::last_write_time(out / "short-a-fidelity1-seed1.h5");
  ASSERT_EQ(wait_for(start({"train", "sweep", (dir / "sweep.toml").string()})), 0);
  const std::string again = file_text(out / "short.csv");
  EXPECT_EQ(occurrences(again, "\n"), 3u) << again;  // the header and the two runs
  for (const char* scene : {"short-a.toml", "short-b.toml"}) {
    EXPECT_NE(again.find(std::string(scene) + ",1,1,"), std::string::npos) << again;
  }
  EXPECT_EQ(again.find(",pool,"), std::string::npos) << "a run was rerun:\n" << again;
  EXPECT_EQ(occurrences(again, ",complete,kept,0,"), 2u) << again;
  EXPECT_EQ(std::filesystem::last_write_time(out / "short-a-fidelity1-seed1.h5"), before);
  // The catalogue feeds the fit; two runs at one condition do not determine the law's nine
  // parameters, so the fit reports it and writes no parameter file.
  EXPECT_EQ(wait_for(start({"train", "fit", (out / "short.csv").string(), "--method", "joint", "--bootstrap", "0",
                            "--no-cross-validation", "-o", (dir / "fit.toml").string()})),
            1);
  EXPECT_FALSE(std::filesystem::exists(dir / "fit.toml"));
  EXPECT_EQ(wait_for(start({"train", "fit", (out / "short.csv").string(), "--hold-out", "no-such-scene", "-o",
                            (dir / "fit.toml").string()})),
            2);
  // Told to accept it, the fit writes the set with the undetermined parameters named (at a
  // bound or without a finite standard error: which, depends on the runs' last bits), and the
  // report scores it on the run held out.
  ASSERT_EQ(wait_for(start({"train", "fit", (out / "short.csv").string(), "--method", "joint", "--bootstrap", "0",
                            "--no-cross-validation", "--hold-out", "short-b", "--accept-bounds", "-o",
                            (dir / "fit.toml").string()})),
            0);
  std::ifstream params(dir / "fit.toml");
  const std::string text((std::istreambuf_iterator<char>(params)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(", not determined by the data"), std::string::npos) << text;
  EXPECT_NE(text.find("cases_held_out = 1"), std::string::npos) << text;
  const auto report = dir / "report";
  ASSERT_EQ(wait_for(start({"train", "report", (dir / "fit.toml").string(), (out / "short.csv").string(), "--out-dir",
                            report.string()})),
            0);
  for (const char* file : {"report.md", "curves.csv", "curves-short-a.png", "curves-short-b.png", "speed_accuracy.csv",
                           "speed_accuracy.png"}) {
    EXPECT_TRUE(std::filesystem::exists(report / file)) << file;
  }
  std::ifstream chart(report / "speed_accuracy.csv");
  std::string header_line, row;
  std::getline(chart, header_line);
  std::getline(chart, row);
  EXPECT_EQ(row.rfind("predictor (fitted law),short-b,1,", 0), 0u) << row;
}

// `train fit --model critical-state` on a drained triaxial run writes a set that `predict`
// uses (on GS-C-1, q = 0: one small run leaves phi_c low, and GS-C-5's q/p' = 1.2 would lie
// above its peak ratio, which predict refuses); a suffusion run is refused and nothing written.
TEST(DemCli, CriticalStateFitOfATriaxialRunMakesAParameterSet) {
  testing::TempDir dir;
  const std::string triaxial = (dir / "rve.h5").string(), params = (dir / "cs.toml").string();
  ASSERT_EQ(wait_for(start({"dem", "configs/scenes/dem/rve-small.toml", "--out", triaxial})), 0);
  ASSERT_EQ(wait_for(start({"train", "fit", "--model", "critical-state", triaxial, "--accept-bounds", "-o", params})), 0);
  EXPECT_EQ(wait_for(start({"check", params})), 0);
  EXPECT_EQ(wait_for(start({"predict", "configs/scenes/element/gs-c-1.toml", "--quiet", "--params", params, "--out",
                            (dir / "p.h5").string()})),
            0);
  write_short_suffusion_scene(dir / "short.toml", "short", "schedule = \"constant\"\ngradient = 4\nduration = 0.02\n");
  const std::string suffusion = (dir / "short.h5").string();
  ASSERT_EQ(wait_for(start({"dem", (dir / "short.toml").string(), "--out", suffusion})), 0);
  EXPECT_EQ(wait_for(start({"train", "fit", "--model", "critical-state", suffusion, "-o", (dir / "no.toml").string()})), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "no.toml"));
}

// Live (not zombie) processes whose command line names `text`.
int live_processes_naming(const std::string& text) {
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmdline(entry.path() / "cmdline"), stat(entry.path() / "stat");
    std::string arguments((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    std::string fields;
    std::getline(stat, fields);
    const std::size_t state = fields.rfind(')');
    const bool zombie = state != std::string::npos && state + 2 < fields.size() && fields[state + 2] == 'Z';
    if (!zombie && arguments.find(text) != std::string::npos) ++found;
  }
  return found;
}

// A sweep killed outright takes its run with it (no orphan goes on writing the run file), and
// the next sweep resumes that run to completion.
TEST(DemCli, AKilledSweepLeavesNoRunBehindAndResumes) {
  testing::TempDir dir;
  const std::string scene = scene_with_frequent_checkpoints(dir).string();
  const auto out = dir / "runs";
  std::ofstream(dir / "sweep.toml") << "kind = \"sweep\"\nname = \"killed\"\nscenes = \"" << scene << "\"\nout_dir = \""
                                    << out.string() << "\"\nprocesses = 1\n";
  const auto run_file = out / "rve-fidelity1-seed1.h5";
  const pid_t sweep = start({"train", "sweep", (dir / "sweep.toml").string()});
  ASSERT_TRUE(kill_when(sweep, run_file, [](const Checkpoint&) { return true; }));
  bool gone = false;
  for (int wait = 0; wait < 100 && !gone; ++wait) {
    gone = live_processes_naming(run_file.string()) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(gone) << "the run outlived its sweep";
  EXPECT_FALSE(RunReader(run_file).complete());
  ASSERT_EQ(wait_for(start({"train", "sweep", (dir / "sweep.toml").string()})), 0);
  EXPECT_TRUE(RunReader(run_file).complete());
  std::ifstream log(run_file.string() + ".log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("resum"), std::string::npos) << text;
}

// `mpirun -np 2 suffusion train sweep`: the cases spread over the two ranks, each run complete,
// the catalogue written once by rank 0 with the rank of every case.
TEST(DemCli, TrainSweepSpreadsCasesOverMpiRanks) {
#ifndef SUFFUSION_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  testing::TempDir dir;
  const auto out = write_two_scene_sweep(dir);
  // Open MPI refuses root unless told; MPICH ignores these.
  const std::string command = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                              SUFFUSION_MPIEXEC + " -np 2 " + SUFFUSION_CLI + " train sweep " +
                              (dir / "sweep.toml").string() + " > " + (dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << std::ifstream(dir / "mpi.log").rdbuf();
  std::ifstream catalogue(out / "short.csv");
  std::string header, line;
  std::getline(catalogue, header);
  std::map<std::string, int> ranks;
  while (std::getline(catalogue, line)) {
    EXPECT_NE(line.find(",complete,rank "), std::string::npos) << line;
    const std::size_t at = line.find("rank ");
    if (at != std::string::npos) ++ranks[line.substr(at, 11)];
  }
  EXPECT_EQ(ranks["rank 0 of 2"], 1);
  EXPECT_EQ(ranks["rank 1 of 2"], 1);
  for (const char* run : {"short-a-fidelity1-seed1.h5", "short-b-fidelity1-seed1.h5"}) {
    EXPECT_EQ(RunReader(out / run).integer_attribute("complete"), 1) << run;
  }
#endif
}

// The message names the step, the limit it exceeds and the scene key to change.
TEST(DemCli, AnUnstableTimeStepIsRefusedAsBadInput) {
  testing::TempDir dir;
  std::ofstream(dir / "fast.toml") << "kind = \"dem\"\nname = \"fast\"\n[sample]\ncoarse_grains = 5\n[time]\nstep = 1e-5\n";
  const pid_t pid = start({"dem", (dir / "fast.toml").string(), "--out", (dir / "fast.h5").string()}, {dir / "log.txt", {}});
  EXPECT_EQ(wait_for(pid), 2);
  const std::string log = file_text(dir / "log.txt");
  EXPECT_NE(log.find("DEM time step 1e-05 s is above the stability limit"), std::string::npos) << log;
  EXPECT_NE(log.find("(key time.step)"), std::string::npos) << log;
}

TEST(DemCli, AFidelityOutsideItsRangeIsRefusedAsBadInput) {
  for (const char* fidelity : {"0", "1001"}) {
    EXPECT_EQ(wait_for(start({"dem", "configs/scenes/rve/suffusion-small.toml", "--fidelity", fidelity})), 2) << fidelity;
  }
}

}  // namespace
}  // namespace suffusion
