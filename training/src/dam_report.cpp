#include "suffusion/training/dam_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/element_files/dam_params_file.hpp"
#include "suffusion/git_describe.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/training/chart.hpp"
#include "suffusion/training/dam_fit.hpp"
#include "suffusion/training/params_text.hpp"
#include "suffusion/training/scene_files.hpp"
#include "suffusion/training/sweep_file.hpp"

namespace suffusion::training {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> settlement_points{"crest", "slope_toe"};

// The step lengths [d] the written model is also measured at.
constexpr std::array<std::size_t, 5> dam_report_step_days{1, 2, 4, 7, 14};

bool held_out(const DamRun& run) {
  if (run.shape == "seasonal") return true;
  const std::size_t digits = run.name.find_first_of("0123456789");
  return digits != std::string::npos && std::stoi(run.name.substr(digits)) % 5 == 4;
}

// The largest |model - reference| / |reference| over the days where |reference| is at least a
// tenth of its largest.
double max_relative_error(const std::vector<double>& model, const std::vector<double>& reference) {
  double largest = 0.0, worst = 0.0;
  for (const double r : reference) largest = std::max(largest, std::abs(r));
  for (std::size_t k = 1; k < reference.size(); ++k) {
    if (std::abs(reference[k]) >= 0.1 * largest && largest > 0.0) {
      worst = std::max(worst, std::abs(model[k] - reference[k]) / std::abs(reference[k]));
    }
  }
  return worst;
}

double max_abs_error(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

double sum_squares(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 1; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

struct PointSeries {
  std::map<std::string, std::vector<double>> settlement, share, fines;  // per point
  std::vector<DamOutput> outputs;                                       // the whole prediction
};

PointSeries model_series(const DamFit& fit, const std::vector<DamOutput>& full, const std::vector<DamOutput>& head_only) {
  PointSeries s;
  s.outputs = full;
  for (std::size_t j = 0; j < fit.point_names.size(); ++j) {
    const std::string& p = fit.point_names[j];
    for (std::size_t k = 0; k < full.size(); ++k) {
      s.settlement[p].push_back(full[k].settlement_m[j]);
      s.share[p].push_back(full[k].settlement_m[j] - head_only[k].settlement_m[j]);
      s.fines[p].push_back(full[k].fines_content[j]);
    }
  }
  return s;
}

struct RunFigures {
  std::string run;
  std::map<std::string, double> settlement_error, share_error, fines_error;  // per point
  std::map<std::string, double> final_settlement_error;                    // on the last day
  double sum_squares_m2 = 0.0;  // settlement at the crest and toe, over days
  std::size_t samples = 0;
  double wall_s = 0.0;
};

struct CellFigures {
  int cells = 0;
  std::vector<RunFigures> runs;
  double rms_m = 0.0, wall_s = 0.0, worst_settlement = 0.0, worst_share = 0.0, worst_fines = 0.0;
  double fitted_rms_m = 0.0, worst_fitted = 0.0;  // on the runs fitted
  std::string worst_where;
};

RunFigures measure(const DamFit& fit, const DamRunPair& pair, PointSeries* keep) {
  DamFit no_strains = fit;
  no_strains.model.soil.suffusion_strains = false;
  const DamPrediction full = predict_dam_run(fit, pair.eroding);
  const PointSeries m = model_series(fit, full.outputs, predict_dam_run(no_strains, pair.eroding).outputs);
  RunFigures f;
  f.run = pair.eroding.name;
  f.wall_s = full.wall_s;
  for (const std::string& p : fit.point_names) {
    const std::vector<double>& fem = pair.eroding.at("settlement_" + p);
    const std::vector<double>& fem_off = pair.consolidating.at("settlement_" + p);
    std::vector<double> fem_share(fem.size());
    for (std::size_t k = 0; k < fem.size(); ++k) fem_share[k] = fem[k] - fem_off[k];
    f.settlement_error[p] = max_relative_error(m.settlement.at(p), fem);
    f.share_error[p] = max_relative_error(m.share.at(p), fem_share);
    f.final_settlement_error[p] = std::abs(m.settlement.at(p).back() - fem.back()) / std::max(std::abs(fem.back()), 1e-300);
    f.fines_error[p] = max_abs_error(m.fines.at(p), pair.eroding.at("fines_content_" + p));
    if (std::find(settlement_points.begin(), settlement_points.end(), p) != settlement_points.end()) {
      f.sum_squares_m2 += sum_squares(m.settlement.at(p), fem);
      f.samples += fem.size() - 1;
    }
  }
  if (keep) *keep = m;
  return f;
}

// The run at every `stride`-th day: the readings of a monitor that reads less often.
DamRun every(const DamRun& run, std::size_t stride) {
  DamRun r = run;
  auto thin = [stride](const std::vector<double>& v) {
    std::vector<double> kept;
    for (std::size_t k = 0; k < v.size(); k += stride) kept.push_back(v[k]);
    return kept;
  };
  r.t_s = thin(run.t_s);
  for (auto& [name, values] : r.series) values = thin(values);
  return r;
}

// The days at which dam-cells.csv compares the cells' gradients with fem_ref's.
constexpr std::size_t gradient_days[] = {1, 5, 10, 20, 40, 80};

// dam-cells.csv's rows of a run: each cell's worst f_c error, its day of half loss in fem_ref and
// in the model, and the ratio of their gradients.
void write_cell_rows(std::ostream& cells, const DamFit& fit, const DamRun& run, const std::vector<DamOutput>& outputs) {
  auto half_day = [&](const std::vector<double>& f) {
    const double half = 0.5 * (f.front() + run.scene.residual_fines_content);
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (f[k] <= half) return static_cast<double>(k);
    }
    return HUGE_VAL;
  };
  for (std::size_t i = 0; i < fit.cell_names.size(); ++i) {
    const std::vector<double>& fem = run.at("fines_content_" + fit.cell_names[i]);
    std::vector<double> model;
    for (const DamOutput& o : outputs) model.push_back(o.cell_fines_content[i]);
    cells << run.name << ',' << fit.cell_names[i] << ',' << max_abs_error(model, fem) << ',' << half_day(fem) << ','
          << half_day(model);
    const std::vector<double>& g = run.at("gradient_" + fit.cell_names[i]);
    for (const std::size_t day : gradient_days) cells << ',' << outputs[day].cell_gradient[i] / g[day];
    cells << '\n';
  }
}

std::vector<double> days_of(const DamRun& run) {
  std::vector<double> d;
  for (const double t : run.t_s) d.push_back(t / units::day);
  return d;
}

std::vector<double> scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

std::string names_of(const std::vector<DamRunPair>& runs) {
  std::string names;
  for (const DamRunPair& p : runs) names += (names.empty() ? "" : ", ") + p.eroding.name;
  return names;
}

void write_params(const DamFitOptions& o, const SweepFile& sweep, const DamFit& fit, const std::vector<DamRunPair>& training,
                  const std::vector<DamRunPair>& testing, const CellFigures& figures) {
  DamParamsFile file;
  file.name = fs::path(o.out).stem().string();
  // The soil of the thesis dam (fem_ref's defaults), which the factors were fitted around; a user's
  // dam edits [soil] and [erosion] of the file.
  const FemScene thesis_dam = make_fem_scene(config::parse_scene("kind = \"fem\"\nname = \"dam\"\n", "thesis dam", {&config::fem_schema()}));
  file.model = fit.model;
  file.model.soil = dam_soil(thesis_dam);
  file.model.total_fines_m2 = dam_section_fines_m2(thesis_dam);
  file.model.initial_head_m = 0.0;
  file.settings = fit.settings;
  file.point_names = fit.point_names;
  file.training_runs = names_of(training);
  file.held_out_runs = names_of(testing);
  file.sweep = sweep.name;
  file.git_describe = SUFFUSION_GIT_DESCRIBE;
  file.created_utc = utc_now();
  file.quality = {{"held_out_rms_settlement_m", figures.rms_m},
                  {"held_out_worst_settlement_error", figures.worst_settlement},
                  {"held_out_worst_erosion_share_error", figures.worst_share},
                  {"held_out_worst_fines_content_error", figures.worst_fines}};
  write_dam_params_file(o.out, file);
}

}  // namespace

int fit_and_report_dam(const DamFitOptions& o, std::ostream& out) {
  const SweepFile sweep = make_sweep(load_kind(o.sweep_file, "sweep"));
  std::vector<std::string> skipped;
  const std::vector<DamRunPair> pairs = read_dam_runs(sweep.out_dir, skipped);
  for (const std::string& s : skipped) out << "skipped      " << s << " (it or its twin without erosion is not complete)\n";
  std::vector<DamRunPair> training, testing;
  for (const DamRunPair& p : pairs) (held_out(p.eroding) ? testing : training).push_back(p);
  if (training.empty() || testing.empty()) throw BadInput("train fit-dam: the sweep needs runs to fit and runs to hold out");
  out << "runs         " << training.size() << " fitted, " << testing.size() << " held out\n";

  std::map<std::string, DamRunPair> fine;  // by the coarse run's name
  if (!o.fine_sweep_file.empty()) {
    std::vector<std::string> fine_skipped;
    for (const DamRunPair& p : read_dam_runs(make_sweep(load_kind(o.fine_sweep_file, "sweep")).out_dir, fine_skipped)) {
      fine.emplace(p.eroding.name.substr(std::string("fine-").size()), p);
    }
  }
  fs::create_directories(o.report_dir);
  std::vector<CellFigures> figures;
  DamFit written;
  for (const int n : o.cell_counts) {
    const DamFit fit = fit_dam(training, n);
    CellFigures c;
    c.cells = n;
    double sum = 0.0;
    std::size_t samples = 0;
    for (const DamRunPair& p : testing) {
      const RunFigures f = measure(fit, p, nullptr);
      sum += f.sum_squares_m2;
      samples += f.samples;
      c.wall_s += f.wall_s / static_cast<double>(testing.size());
      for (const std::string& point : settlement_points) {
        if (f.settlement_error.at(point) > c.worst_settlement) {
          c.worst_settlement = f.settlement_error.at(point);
          c.worst_where = f.run + " at " + point;
        }
        c.worst_share = std::max(c.worst_share, f.share_error.at(point));
      }
      for (const auto& [point, e] : f.fines_error) c.worst_fines = std::max(c.worst_fines, e);
      c.runs.push_back(f);
    }
    c.rms_m = std::sqrt(sum / static_cast<double>(samples));
    double fitted_sum = 0.0;  // the same on the runs fitted: what the model's form can reach
    std::size_t fitted_samples = 0;
    for (const DamRunPair& p : training) {
      const RunFigures f = measure(fit, p, nullptr);
      fitted_sum += f.sum_squares_m2;
      fitted_samples += f.samples;
      for (const std::string& point : settlement_points) c.worst_fitted = std::max(c.worst_fitted, f.settlement_error.at(point));
    }
    c.fitted_rms_m = std::sqrt(fitted_sum / static_cast<double>(fitted_samples));
    out << "cells " << std::setw(2) << n << "     rms settlement " << std::setprecision(3) << c.rms_m * 1e3
        << " mm; worst settlement error " << 100.0 * c.worst_settlement << " % (" << c.worst_where << "), erosion's share "
        << 100.0 * c.worst_share << " %, fines content " << c.worst_fines << "; " << c.wall_s * 1e3
        << " ms a run; on the runs fitted: rms " << c.fitted_rms_m * 1e3 << " mm, worst " << 100.0 * c.worst_fitted << " %\n";
    figures.push_back(c);
    if (n == o.written_cells) written = fit;
  }
  if (written.model.cell_count == 0) throw BadInput("train fit-dam: --cells " + std::to_string(o.written_cells) + " is not among the fitted counts");
  const CellFigures& written_figures = *std::find_if(figures.begin(), figures.end(), [&](const CellFigures& c) {
    return c.cells == o.written_cells;
  });
  write_params(o, sweep, written, training, testing, written_figures);
  out << "parameters   " << o.out << " (" << o.written_cells << " cells: " << [&] {
    std::string names;
    for (const std::string& c : written.cell_names) names += (names.empty() ? "" : " ") + c;
    return names;
  }() << ")\n";

  // Per held-out run: the figures of the written fit, and its curves with fem_ref's.
  std::ofstream table(fs::path(o.report_dir) / "dam-held-out.csv");
  table << "run,point,settlement_error,erosion_share_error,fines_content_error,final_settlement_error\n";
  std::ofstream cells(fs::path(o.report_dir) / "dam-cells.csv");
  cells << "run,cell,fines_content_error,fem_day_half_loss,model_day_half_loss";
  for (const std::size_t day : gradient_days) cells << ",gradient_ratio_day" << day;  // the model's over fem_ref's
  cells << '\n';
  for (const DamRunPair& p : testing) {
    PointSeries m;
    const RunFigures f = measure(written, p, &m);
    write_cell_rows(cells, written, p.eroding, m.outputs);
    for (const std::string& point : written.point_names) {
      table << f.run << ',' << point << ',' << f.settlement_error.at(point) << ',' << f.share_error.at(point) << ','
            << f.fines_error.at(point) << ',' << f.final_settlement_error.at(point) << '\n';
    }
    const std::vector<double> days = days_of(p.eroding);
    Chart settlement{p.eroding.name + ": settlement, dam model (" + std::to_string(written.model.cell_count) +
                         " cells) and fem_ref", "time [d]", "settlement [mm]", false, false, {}, "top left"};
    Chart fines{p.eroding.name + ": fines content, dam model and fem_ref", "time [d]", "f_c [-]", false, false, {}, "top right"};
    int colour = 1;
    for (const std::string& point : settlement_points) {
      settlement.series.push_back({point + " fem_ref 1 m", days, scaled(p.eroding.at("settlement_" + point), 1e3), false, colour});
      settlement.series.push_back({point + " dam model", days, scaled(m.settlement.at(point), 1e3), true, colour});
      fines.series.push_back({point + " fem_ref 1 m", days, p.eroding.at("fines_content_" + point), false, colour});
      fines.series.push_back({point + " dam model", days, m.fines.at(point), true, colour});
      if (const auto it = fine.find(p.eroding.name); it != fine.end()) {
        settlement.series.push_back({point + " fem_ref 0.5 m", days, scaled(it->second.eroding.at("settlement_" + point), 1e3),
                                     false, colour + 4});
        fines.series.push_back({point + " fem_ref 0.5 m", days, it->second.eroding.at("fines_content_" + point), false, colour + 4});
      }
      ++colour;
    }
    draw_png(settlement, (fs::path(o.report_dir) / (p.eroding.name + "-settlement.png")).string());
    draw_png(fines, (fs::path(o.report_dir) / (p.eroding.name + "-fines.png")).string());
  }

  // The coarse mesh's own error: fem_ref 1 m against 0.5 m wherever a fine twin ran, and the dam
  // model against the fine mesh on the same runs (fitted or held out).
  double fem_coarse_sum = 0.0, model_fine_sum = 0.0, fem_coarse_wall = 0.0, fem_fine_wall = 0.0;
  std::size_t fine_samples = 0, fine_runs = 0;
  for (const DamRunPair& p : pairs) {
    const auto it = fine.find(p.eroding.name);
    if (it == fine.end()) continue;
    PointSeries m;
    measure(written, p, &m);
    for (const std::string& point : settlement_points) {
      const std::vector<double>& reference = it->second.eroding.at("settlement_" + point);
      fem_coarse_sum += sum_squares(p.eroding.at("settlement_" + point), reference);
      model_fine_sum += sum_squares(m.settlement.at(point), reference);
      fine_samples += reference.size() - 1;
    }
    fem_coarse_wall += p.eroding.wall_s;
    fem_fine_wall += it->second.eroding.wall_s;
    ++fine_runs;
  }

  // Speed against accuracy: the model at each cell count against fem_ref coarse on the held-out
  // runs; where fine runs exist, fem_ref coarse and the model against the fine mesh.
  Chart speed{"dam: rms settlement error (crest, slope toe) against wall time per run", "wall time per run [s]",
              "rms settlement error [m]", true, true, {}, "top right"};
  std::vector<double> x, y;
  for (const CellFigures& c : figures) {
    x.push_back(c.wall_s);
    y.push_back(c.rms_m);
  }
  speed.series.push_back({"dam model, N = " + std::to_string(o.cell_counts.front()) + ".." + std::to_string(o.cell_counts.back()) +
                              " cells, vs fem_ref 1 m", x, y, false, 1});
  out << std::setprecision(4);
  double fem_wall = 0.0;
  for (const DamRunPair& p : testing) fem_wall += p.eroding.wall_s / static_cast<double>(testing.size());
  out << "fem_ref 1 m  " << fem_wall << " s a run (held-out runs' own wall time)\n";
  if (fine_samples > 0) {
    const double runs = static_cast<double>(fine_runs);
    const double coarse_rms = std::sqrt(fem_coarse_sum / static_cast<double>(fine_samples));
    const double model_rms = std::sqrt(model_fine_sum / static_cast<double>(fine_samples));
    speed.series.push_back({"fem_ref 1 m vs 0.5 m", {fem_coarse_wall / runs}, {coarse_rms}, true, 2});
    speed.series.push_back({"dam model (" + std::to_string(o.written_cells) + " cells) vs 0.5 m", {written_figures.wall_s}, {model_rms},
                            true, 3});
    out << "fem_ref 0.5 m " << fem_fine_wall / runs << " s a run (" << fine_runs << " runs; fem_ref 1 m on them "
        << fem_coarse_wall / runs << " s); fem_ref 1 m against it: rms " << coarse_rms * 1e3
        << " mm; the dam model against it: rms " << model_rms * 1e3 << " mm\n";
  }

  // The written model stepped at longer intervals (readings and sub-steps every `stride` days),
  // measured at those days against fem_ref and against its own daily steps (what the longer
  // steps alone cost): the speed a forecast gains against the accuracy it loses.
  std::vector<PointSeries> daily(testing.size());
  for (std::size_t r = 0; r < testing.size(); ++r) measure(written, testing[r], &daily[r]);
  std::vector<double> step_x, step_y;
  for (const std::size_t stride : dam_report_step_days) {
    DamFit stepped = written;
    stepped.settings.max_step_s = static_cast<double>(stride) * units::day;
    double sum = 0.0, wall = 0.0, worst = 0.0, own_sum = 0.0;
    std::size_t samples = 0;
    for (std::size_t r = 0; r < testing.size(); ++r) {
      const DamRunPair& p = testing[r];
      PointSeries m;
      const RunFigures f = measure(stepped, {every(p.eroding, stride), every(p.consolidating, stride)}, &m);
      sum += f.sum_squares_m2;
      samples += f.samples;
      wall += f.wall_s / static_cast<double>(testing.size());
      for (const std::string& point : settlement_points) {
        worst = std::max(worst, f.settlement_error.at(point));
        for (std::size_t k = 1; k < m.settlement.at(point).size(); ++k) {
          own_sum += std::pow(m.settlement.at(point)[k] - daily[r].settlement.at(point)[k * stride], 2);
        }
      }
    }
    step_x.push_back(wall);
    step_y.push_back(std::sqrt(sum / static_cast<double>(samples)));
    out << "steps " << std::setw(2) << stride << " d   rms settlement " << std::setprecision(3) << step_y.back() * 1e3
        << " mm (against its daily steps " << std::sqrt(own_sum / static_cast<double>(samples)) * 1e3
        << " mm); worst settlement error " << 100.0 * worst << " %; " << wall * 1e3 << " ms a run (" << o.written_cells
        << " cells)\n";
  }
  speed.series.push_back({"dam model (" + std::to_string(o.written_cells) + " cells), steps of " +
                              std::to_string(dam_report_step_days.front()) + ".." +
                              std::to_string(dam_report_step_days.back()) + " d, vs fem_ref 1 m",
                          step_x, step_y, false, 4});
  draw_png(speed, (fs::path(o.report_dir) / "dam-speed-accuracy.png").string());
  out << "report       " << o.report_dir << "/{dam-held-out.csv,dam-speed-accuracy.png,RUN-settlement.png,RUN-fines.png}\n";
  return 0;
}

}  // namespace suffusion::training
