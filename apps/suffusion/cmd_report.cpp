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

void add_report(CLI::App& app, int& exit_code) {
  auto* report = app.add_subcommand("report", "reports with charts: integrators");
  report->require_subcommand(1);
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
    const ElementModel model(element_params(scene, load_params(options->params)));
    const OutputTimes output{scene.end_time_s, report_interval_s};
    const ElementSeries reference = integrate_cvode(model, scene.gradient, output, 1e-12, 1e-16);

    std::vector<Measurement> results;
    for (double step : {600.0, 300.0, 120.0, 60.0, 20.0, 5.0}) {
      results.push_back(measure("rk4", step, [&] {
        return integrate_rk4(model, scene.gradient, output, step);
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
    for (const Measurement& m : results) {
      csv << m.integrator << ',' << m.setting << ',' << m.seconds << ',' << m.error << ','
          << m.stop_time_difference_s << ',' << m.evaluations << '\n';
      ChartSeries& s = m.integrator == "rk4" ? rk4 : cvode;
      s.x.push_back(m.seconds);
      s.y.push_back(std::max(m.error, 1e-16));
      std::cout << m.integrator << " " << m.setting << ": " << m.seconds * 1e3 << " ms, error "
                << m.error << ", stop time off by " << m.stop_time_difference_s << " s\n";
    }
    chart.series = {rk4, cvode};
    draw_png(chart, base + ".png");
    std::cout << "wrote " << base << ".csv and " << base << ".png\n";
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
