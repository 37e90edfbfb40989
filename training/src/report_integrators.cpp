#include "suffusion/training/report_integrators.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/training/chart.hpp"

namespace suffusion::training {

namespace {

constexpr double report_interval_s = 600.0;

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

void report_integrators(const ElementModel& model, const ElementScene& scene, const std::string& out_dir,
                        std::ostream& out) {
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

  std::filesystem::create_directories(out_dir);
  const std::string base = out_dir + "/integrators-" + scene.name;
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
    out << m.integrator << " " << m.setting << ": " << m.seconds * 1e3 << " ms, error " << m.error
        << ", stop time off by " << m.stop_time_difference_s << " s\n";
  }
  chart.series = {rk4, exponential, rosenbrock, cvode};
  draw_png(chart, base + ".png");
  out << "wrote " << base << ".csv and " << base << ".png\n";
}

}  // namespace suffusion::training
