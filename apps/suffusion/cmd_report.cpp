// `suffusion report integrators [SCENE] [--out-dir DIR]`: the speed-versus-accuracy chart of
// the element integrators. Each integrator and setting runs the scene repeatedly (the best
// wall time of the repeats counts); its error is the largest difference in mass loss ratio
// from a CVODE run at rtol 1e-12 over the reference's rows (a run that failed earlier holds
// its last value). Rows every 10 min, so that
// fixed steps up to 10 min are not cut by the output times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "chart.hpp"
#include "commands.hpp"
#include "element_run.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/predictor/thesis_cases.hpp"

namespace suffusion::cli {

namespace {

constexpr double report_interval_s = 600.0;

struct ReportOptions {
  std::string scene_file = "configs/default.toml";
  std::string out_dir = "docs/figures";
  std::string params;
};

struct Measurement {
  std::string integrator;
  double setting;  // step [s] or relative tolerance
  double seconds;
  double error;
  double stop_time_difference_s;
  long evaluations;
};

template <class Run>
Measurement measure(const std::string& name, double setting, Run run, const ElementSeries& reference) {
  using clock = std::chrono::steady_clock;
  ElementSeries series;
  double best = 1e300;
  double spent = 0.0;
  for (int repeat = 0; repeat < 3 || (spent < 0.3 && repeat < 1000); ++repeat) {
    const auto start = clock::now();
    series = run();
    const double seconds = std::chrono::duration<double>(clock::now() - start).count();
    best = std::min(best, seconds);
    spent += seconds;
  }
  // Over the reference's rows; a run that stopped (failed) earlier holds its last value.
  double error = 0.0;
  for (std::size_t r = 0; r < reference.rows.size(); ++r) {
    const ElementResponse& row = r < series.rows.size() ? series.rows[r] : series.rows.back();
    error = std::max(error, std::fabs(row.mass_loss - reference.rows[r].mass_loss));
  }
  const double stop = series.completed ? series.time_s.back() : series.stop_time_s;
  const double reference_stop = reference.completed ? reference.time_s.back() : reference.stop_time_s;
  return {name, setting, best, error, std::fabs(stop - reference_stop), series.evaluations};
}

}  // namespace

namespace {

// The eleven CFD-DEM cases of thesis Table 6.2 as element runs: final mass loss per case (CSV,
// Markdown table on stdout) and m_e(t) of each (PNG).
void report_thesis_cases(const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const std::string base = out_dir + "/thesis-table6-2";
  std::ofstream csv(base + ".csv");
  if (!csv) throw BadInput("report: cannot write " + base + ".csv");
  csv << "case,gradient,mean_stress_kPa,stress_ratio,void_ratio,duration_s,final_mass_loss_percent,"
         "final_permeability_ratio,final_axial_strain_percent\n";
  std::cout << "| case | i | p' [kPa] | eta | m_e at end [%] | k/k0 at end | eps_a at end [%] |\n"
            << "|---|---|---|---|---|---|---|\n";
  Chart chart{"Thesis Table 6.2 cases: element model (Table 6.3 erosion law)", "time [s]",
              "mass loss ratio [%]", false, false, {}};
  for (const ThesisCase& c : thesis_table_6_2_cases) {
    const ElementParams params = thesis_case_params(c);
    const ElementSeries s = integrate_cvode(ElementModel(params), GradientSchedule::constant(c.gradient),
                                            {c.duration_s, 0.1}, 1e-8, 1e-12);
    const ElementResponse& end = s.rows.back();
    char line[256];
    std::snprintf(line, sizeof line, "| %d | %g | %g | %g | %.2f | %.3f | %.4f |\n", c.number, c.gradient,
                  c.mean_stress_Pa / 1e3, c.stress_ratio, 100 * end.mass_loss,
                  end.permeability_m_s / params.permeability.initial_m_s, 100 * end.axial_strain);
    std::cout << line;
    csv << c.number << ',' << c.gradient << ',' << c.mean_stress_Pa / 1e3 << ',' << c.stress_ratio << ','
        << c.void_ratio << ',' << c.duration_s << ',' << 100 * end.mass_loss << ','
        << end.permeability_m_s / params.permeability.initial_m_s << ',' << 100 * end.axial_strain << '\n';
    std::snprintf(line, sizeof line, "%d: i = %g, p' = %g kPa, eta = %g", c.number, c.gradient,
                  c.mean_stress_Pa / 1e3, c.stress_ratio);
    ChartSeries curve{line, {}, {}};
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      curve.x.push_back(s.time_s[k]);
      curve.y.push_back(100 * s.rows[k].mass_loss);
    }
    chart.series.push_back(curve);
  }
  draw_png(chart, base + ".png");
  std::cout << "wrote " << base << ".csv and " << base << ".png\n";
}

// The laboratory tests GS-C-1, 5, 6 of thesis §6.4 (Table 6.4 parameters, the Chang & Zhang
// schedule, RK4 at 1-min steps): the series (CSV), a Markdown table every hour on stdout, and
// mass loss, permeability ratio and axial strain against time (three PNGs, after Fig 6.14).
void report_thesis_laboratory(const std::string& out_dir) {
  struct Test {
    const char* name;
    double deviatoric_Pa;
  };
  constexpr Test tests[] = {{"GS-C-1", 0.0}, {"GS-C-5", 100e3}, {"GS-C-6", 150e3}};
  constexpr double end_s = 300 * 60.0;
  const GradientSchedule schedule = GradientSchedule::chang_zhang(600.0, 120.0, end_s);
  const std::string base = out_dir + "/thesis-laboratory";
  std::filesystem::create_directories(out_dir);
  std::ofstream csv(base + ".csv");
  if (!csv) throw BadInput("report: cannot write " + base + ".csv");
  csv << "test,time_min,gradient,mass_loss_percent,final_mass_loss_percent,permeability_ratio,"
         "axial_strain_percent,peak_stress_ratio\n";
  Chart mass{"GS-C-1, 5, 6 (thesis Fig 6.14a): element model, Table 6.4", "time [min]",
             "mass loss ratio [% of the fines]", false, false, {}};
  Chart conductivity{"GS-C-1, 5, 6 (thesis Fig 6.14b): element model, Table 6.4", "time [min]",
                     "k / k(0) [-]", false, false, {}};
  Chart strain{"GS-C-1, 5, 6 (thesis Fig 6.14c): element model, Table 6.4", "time [min]",
               "axial strain [%]", false, false, {}};
  std::cout << "| test | q [kPa] | m_e at 60 / 120 / 180 / 240 / 300 min [%] | k/k(0) at end | eps_a at end [%] | end |\n"
            << "|---|---|---|---|---|---|\n";
  for (const Test& t : tests) {
    const ElementParams params = thesis_laboratory_params(t.deviatoric_Pa);
    const double k0 = params.permeability.initial_m_s;
    const ElementSeries s = integrate_rk4(ElementModel(params), schedule, {end_s, 60.0}, 60.0);
    ChartSeries m{t.name, {}, {}}, k{t.name, {}, {}}, e{t.name, {}, {}};
    std::string hourly;
    for (std::size_t r = 0; r < s.rows.size(); ++r) {
      const ElementResponse& row = s.rows[r];
      const double minutes = s.time_s[r] / 60.0;
      csv << t.name << ',' << minutes << ',' << s.gradient[r] << ',' << 100 * row.mass_loss << ','
          << 100 * row.final_mass_loss << ',' << row.permeability_m_s / k0 << ',' << 100 * row.axial_strain
          << ',' << row.peak_stress_ratio << '\n';
      m.x.push_back(minutes);
      m.y.push_back(100 * row.mass_loss);
      k.x.push_back(minutes);
      k.y.push_back(row.permeability_m_s / k0);
      e.x.push_back(minutes);
      e.y.push_back(100 * row.axial_strain);
      if (r > 0 && r % 60 == 0) hourly += (hourly.empty() ? "" : " / ") + format_fixed(100 * row.mass_loss, 1);
    }
    const ElementResponse& end = s.rows.back();
    const std::string how = s.completed ? "holds" : "fails at " + format_fixed(s.stop_time_s / 60.0, 0) + " min";
    std::cout << "| " << t.name << " | " << t.deviatoric_Pa / 1e3 << " | " << hourly << " | "
              << format_fixed(end.permeability_m_s / k0, 2) << " | " << format_fixed(100 * end.axial_strain, 3) << " | "
              << how << " |\n";
    mass.series.push_back(m);
    conductivity.series.push_back(k);
    strain.series.push_back(e);
  }
  draw_png(mass, base + "-mass-loss.png");
  draw_png(conductivity, base + "-permeability.png");
  draw_png(strain, base + "-axial-strain.png");
  std::cout << "wrote " << base << ".csv and " << base << "-{mass-loss,permeability,axial-strain}.png\n";
}

}  // namespace

void add_report(CLI::App& app, int& exit_code) {
  auto* report = app.add_subcommand("report", "reports with charts: integrators, thesis, rve, trends, fidelity");
  auto* thesis = report->add_subcommand(
      "thesis",
      "the thesis' CFD-DEM cases (Table 6.2) and laboratory tests (GS-C-1, 5, 6) as element "
      "runs (tables, CSV + PNG)");
  auto thesis_dir = std::make_shared<std::string>("docs/figures");
  thesis->add_option("--out-dir", *thesis_dir, "where the CSV and PNG go (default: docs/figures)");
  thesis->footer("Example: suffusion report thesis --out-dir docs/figures");
  thesis->callback([thesis_dir, &exit_code] {
    report_thesis_cases(*thesis_dir);
    report_thesis_laboratory(*thesis_dir);
    exit_code = exit_ok;
  });
  report->require_subcommand(1);
  add_report_rve(*report, exit_code);
  add_report_trends(*report, exit_code);
  add_report_fidelity(*report, exit_code);
  auto* integrators = report->add_subcommand(
      "integrators", "speed against accuracy of the element integrators (CSV + PNG)");
  auto options = std::make_shared<ReportOptions>();
  integrators->add_option("scene", options->scene_file, "element scene (default: configs/default.toml)");
  integrators->add_option("-p,--params", options->params, "parameter file (default: thesis Table 6.4)");
  integrators->add_option("--out-dir", options->out_dir, "where the CSV and PNG go (default: docs/figures)");
  integrators->footer("Example: suffusion report integrators configs/default.toml --out-dir docs/figures");
  report->footer("Example: suffusion report integrators");
  integrators->callback([options, &exit_code] {
    const ElementScene scene = load_element_scene(options->scene_file);
    const ElementModel model(element_params(scene, load_params(options->params, scene)));
    const OutputRequest output{scene.end_time_s, report_interval_s};
    const ElementSeries reference = integrate_cvode(model, scene.gradient, output, 1e-12, 1e-16);

    std::vector<Measurement> results;
    for (double step : {600.0, 300.0, 120.0, 60.0, 20.0, 5.0}) {
      results.push_back(measure("rk4", step, [&] {
        return integrate_rk4(model, scene.gradient, output, step);
      }, reference));
    }
    for (double step : {600.0, 300.0, 120.0, 60.0, 20.0, 5.0}) {
      results.push_back(measure("exponential", step, [&] {
        return integrate_exponential(model, scene.gradient, output, step);
      }, reference));
    }
    for (double step : {600.0, 300.0, 120.0, 60.0, 20.0, 5.0}) {
      results.push_back(measure("rosenbrock", step, [&] {
        return integrate_rosenbrock(model, scene.gradient, output, step);
      }, reference));
    }
    for (double rtol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10}) {
      results.push_back(measure("cvode", rtol, [&] {
        return integrate_cvode(model, scene.gradient, output, rtol, rtol * 1e-4);
      }, reference));
    }

    std::filesystem::create_directories(options->out_dir);
    const std::string base = options->out_dir + "/integrators-" + scene.name;
    std::ofstream csv(base + ".csv");
    if (!csv) throw BadInput("report: cannot write " + base + ".csv");
    csv << "integrator,setting,wall_seconds,max_mass_loss_error,stop_time_difference_s,rhs_evaluations\n";
    csv.precision(6);
    Chart chart{"Element integrators on " + scene.name + ": error against wall time",
                "wall time per run [s]", "max |m_e - m_e,ref| [-]", true, true, {}};
    ChartSeries rk4{"RK4, steps 600 s ... 5 s", {}, {}};
    ChartSeries cvode{"CVODE BDF, rtol 1e-3 ... 1e-10", {}, {}};
    ChartSeries exponential{"exponential midpoint, steps 600 s ... 5 s", {}, {}};
    ChartSeries rosenbrock{"Rosenbrock ROS2, steps 600 s ... 5 s", {}, {}};
    for (const Measurement& m : results) {
      csv << m.integrator << ',' << m.setting << ',' << m.seconds << ',' << m.error << ','
          << m.stop_time_difference_s << ',' << m.evaluations << '\n';
      ChartSeries& s = m.integrator == "rk4"          ? rk4
                       : m.integrator == "cvode"      ? cvode
                       : m.integrator == "rosenbrock" ? rosenbrock
                                                      : exponential;
      s.x.push_back(m.seconds);
      s.y.push_back(std::max(m.error, 1e-16));
      std::cout << m.integrator << " " << m.setting << ": " << m.seconds * 1e3 << " ms, error "
                << m.error << ", stop time off by " << m.stop_time_difference_s << " s\n";
    }
    chart.series = {rk4, exponential, rosenbrock, cvode};
    draw_png(chart, base + ".png");
    std::cout << "wrote " << base << ".csv and " << base << ".png\n";
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
