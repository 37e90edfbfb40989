#include "suffusion/training/dam_fit.hpp"

#include <Eigen/Dense>
#include <nlopt.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion::training {

namespace {

constexpr double minimum_mean_stress_Pa = 1e3;  // fem_ref's floor of p' in the erosion law
constexpr double near_peak = 0.9;               // the highest stress ratio a cell is given, of M_p

std::vector<std::string> candidates(const DamRun& run) {
  std::vector<std::string> names;
  for (int k = 0;; ++k) {
    const std::string name = std::string("c") + (k < 10 ? "0" : "") + std::to_string(k);
    if (!run.series.count("gradient_" + name)) break;
    names.push_back(name);
  }
  if (names.empty()) throw BadInput("train fit-dam: run " + run.name + " has no candidate cells (watched points c00, c01, ...)");
  return names;
}

// Least squares with a small ridge (relative to the normal matrix's diagonal), so that
// collinear strains give bounded weights; non_negative: by active set (Lawson-Hanson).
Eigen::VectorXd solve_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, bool non_negative) {
  Eigen::MatrixXd normal = A.transpose() * A;
  const double ridge = 1e-10 * std::max(normal.diagonal().maxCoeff(), 1e-300);
  normal.diagonal().array() += ridge;
  const Eigen::VectorXd rhs = A.transpose() * b;
  if (!non_negative) return normal.ldlt().solve(rhs);
  const Eigen::Index n = A.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> free(static_cast<std::size_t>(n), false);
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    const Eigen::VectorXd w = rhs - normal * x;
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!free[static_cast<std::size_t>(i)] && w[i] > 1e-14 * rhs.cwiseAbs().maxCoeff() && (best < 0 || w[i] > w[best])) best = i;
    }
    if (best < 0) break;
    free[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * n + 10; ++inner) {
      std::vector<Eigen::Index> f;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (free[static_cast<std::size_t>(i)]) f.push_back(i);
      }
      Eigen::MatrixXd sub(f.size(), f.size());
      Eigen::VectorXd sub_rhs(f.size());
      for (std::size_t r = 0; r < f.size(); ++r) {
        sub_rhs[static_cast<Eigen::Index>(r)] = rhs[f[r]];
        for (std::size_t c = 0; c < f.size(); ++c) sub(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = normal(f[r], f[c]);
      }
      const Eigen::VectorXd z = sub.ldlt().solve(sub_rhs);
      if ((z.array() > 0.0).all()) {
        x.setZero();
        for (std::size_t r = 0; r < f.size(); ++r) x[f[r]] = z[static_cast<Eigen::Index>(r)];
        break;
      }
      double alpha = 1.0;  // step toward z until a free variable meets zero
      for (std::size_t r = 0; r < f.size(); ++r) {
        const double zr = z[static_cast<Eigen::Index>(r)];
        if (zr <= 0.0) alpha = std::min(alpha, x[f[r]] / (x[f[r]] - zr));
      }
      for (std::size_t r = 0; r < f.size(); ++r) {
        x[f[r]] += alpha * (z[static_cast<Eigen::Index>(r)] - x[f[r]]);
        if (x[f[r]] <= 1e-300) {
          x[f[r]] = 0.0;
          free[static_cast<std::size_t>(f[r])] = false;
        }
      }
    }
  }
  return x;
}

// A daily series through the model's lag, starting at 0 (the rows the fits read start at 1).
std::vector<double> lagged(const std::vector<double>& x, double dt_s, double tau_s) {
  const LagStep step = LagStep::of(tau_s, dt_s);
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t k = 1; k < x.size(); ++k) y[k] = step(y[k - 1], x[k - 1], x[k]);
  return y;
}

double porosity_of(const DamSoilParams& soil, double fines_content) {
  const double solid = (1.0 - soil.initial_porosity) * (1.0 - soil.initial_fines_content);
  return 1.0 - solid / (1.0 - fines_content);
}

// The rows of the daily series used for fits: after the undrained start.
constexpr std::size_t first_row = 1;

struct CellTrajectories {  // per training run, per cell: the model's strains and losses
  std::vector<std::vector<std::vector<double>>> volumetric, shear, loss, fines;
};

}  // namespace

DamSoilParams dam_soil(const FemScene& s) {
  DamSoilParams soil;
  soil.initial_porosity = s.initial_porosity;
  soil.initial_fines_content = s.initial_fines_content;
  soil.permeability = scene_permeability(s);
  soil.erosion = scene_erosion_law(s);
  soil.critical_state = s.critical_state;
  soil.suffusion_strains = s.suffusion_strains;
  return soil;
}

double dam_section_fines_m2(const FemScene& s) {
  const double area_m2 = s.length_m * s.foundation_height_m + 0.5 * (s.crest_half_width_m + s.toe_x_m()) * s.dam_height_m;
  return area_m2 * (1.0 - s.initial_porosity) * s.initial_fines_content;
}

namespace {

DamModelParams with_soil(DamModelParams model, const DamRun& run) {
  const bool strains = model.soil.suffusion_strains;  // false: the head's share alone
  model.soil = dam_soil(run.scene);
  model.soil.suffusion_strains = model.soil.suffusion_strains && strains;
  model.total_fines_m2 = dam_section_fines_m2(run.scene);
  model.initial_head_m = run.at("head_drop").front();
  return model;
}

std::vector<DamOutput> simulate(const DamModelParams& model, const DamSettings& settings, const DamRun& run) {
  const DamModelParams p = with_soil(model, run);
  if (const ParameterCheck problem = check(p)) {
    throw std::runtime_error(std::string("train fit-dam: the fitted dam model is refused: ") + problem->parameter + " = " +
                             std::to_string(problem->value));
  }
  DamModel dam(p, settings);
  std::vector<DamOutput> out{dam.output()};
  const std::vector<double>& head = run.at("head_drop");
  for (std::size_t k = 1; k < run.t_s.size(); ++k) {
    DamOutput o;
    const suffusion_status status = dam.step({run.t_s[k], head[k]}, o);
    if (status != SUFFUSION_OK) throw std::runtime_error(std::string("train fit-dam: ") + suffusion_status_message(status));
    out.push_back(o);
  }
  return out;
}

class DamFitter {
 public:
  DamFitter(const std::vector<DamRunPair>& runs) : runs_(runs), names_(candidates(runs.front().eroding)) {
    settings_.calibrated_head_min_m = std::numeric_limits<double>::infinity();
    settings_.calibrated_head_max_m = 0.0;
    for (const DamRunPair& r : runs_) {
      for (const double h : r.eroding.at("head_drop")) {
        settings_.calibrated_head_min_m = std::min(settings_.calibrated_head_min_m, h);
        settings_.calibrated_head_max_m = std::max(settings_.calibrated_head_max_m, h);
      }
    }
  }

  DamFit fit(int cells) {
    if (cells < 1 || cells > dam_max_cells || cells > static_cast<int>(names_.size())) {
      throw BadInput("train fit-dam: " + std::to_string(cells) + " cells; accepted 1 to " +
                     std::to_string(std::min<std::size_t>(dam_max_cells, names_.size())) + " (the sweep's candidates)");
    }
    // Forward selection on the model with every candidate's own trajectory.
    std::vector<int> all(names_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    DamModelParams everything = cell_part(all);
    const CellTrajectories full = trajectories(everything, all.size());
    std::vector<int> kept;
    while (static_cast<int>(kept.size()) < cells) {
      int best = -1;
      double best_misfit = HUGE_VAL;
      for (const int c : all) {
        if (std::find(kept.begin(), kept.end(), c) != kept.end()) continue;
        std::vector<int> trial = kept;
        trial.push_back(c);
        const double misfit = settlement_misfit(full, trial);
        if (misfit < best_misfit) {
          best_misfit = misfit;
          best = c;
        }
      }
      kept.push_back(best);
    }
    std::sort(kept.begin(), kept.end());
    DamModelParams model = cell_part(kept);
    fit_points(model, kept);
    DamFit fit{with_soil(model, runs_.front().eroding), settings_, {}, dam_monitored_points};
    for (const int c : kept) fit.cell_names.push_back(names_[static_cast<std::size_t>(c)]);
    return fit;
  }

 private:
  const std::vector<double>& series(const DamRun& run, const std::string& what, int cell) const {
    return run.at(what + "_" + names_[static_cast<std::size_t>(cell)]);
  }

  // Gradients, stresses, discharge, resistance shares and the erosion scale of the cells `kept`.
  DamModelParams cell_part(const std::vector<int>& kept) const {
    DamModelParams m;
    m.cell_count = static_cast<int>(kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      double gh = 0.0, hh = 0.0, p = 0.0, q = 0.0, n = 0.0;
      for (const DamRunPair& r : runs_) {
        const std::vector<double>& h = r.consolidating.at("head_drop");
        const std::vector<double>& g = series(r.consolidating, "gradient", kept[i]);
        const std::vector<double>& pm = series(r.consolidating, "mean_stress", kept[i]);
        const std::vector<double>& qm = series(r.consolidating, "deviatoric_stress", kept[i]);
        for (std::size_t k = first_row; k < h.size(); ++k) {
          gh += g[k] * h[k];
          hh += h[k] * h[k];
          p += pm[k];
          q += qm[k];
          n += 1.0;
        }
      }
      DamCellParams& cell = m.cells[i];
      cell.gradient_per_head = gh / hh;
      cell.mean_stress_Pa = std::max(p / n, minimum_mean_stress_Pa);
      // Below the peak strength of every training soil's initial state, where the strains of
      // Eq 6.41 are finite (fem_ref's points near the surface sit at it: they do not strain).
      double peak = HUGE_VAL;
      for (const DamRunPair& r : runs_) {
        const DamSoilParams soil = dam_soil(r.eroding.scene);
        const double e0 = soil.initial_porosity / (1.0 - soil.initial_porosity);
        peak = std::min(peak, strength_ratios(at_stress(soil.critical_state, cell.mean_stress_Pa, 0.0), e0,
                                              soil.initial_fines_content).peak);
      }
      cell.deviatoric_stress_Pa = std::clamp(q / n, 0.0, near_peak * peak * cell.mean_stress_Pa);
      cell.area_m2 = 1.0;  // fitted with the points (fit_points)
    }
    double qh = 0.0, hh = 0.0;
    for (const DamRunPair& r : runs_) {
      const std::vector<double>& h = r.consolidating.at("head_drop");
      const std::vector<double>& discharge = r.consolidating.at("discharge");
      const double k0 = r.consolidating.scene.permeability_m_s;
      for (std::size_t k = first_row; k < h.size(); ++k) {
        qh += discharge[k] * k0 * h[k];
        hh += k0 * h[k] * k0 * h[k];
      }
    }
    m.discharge_shape_factor = qh / hh;
    fit_resistance(m, kept);
    m.total_fines_m2 = 1.0;
    m.erosion_scale = fit_erosion_scale(m, kept);
    refine_erosion(m, kept);
    return m;
  }

  void fit_resistance(DamModelParams& m, const std::vector<int>& kept) const {
    std::vector<std::array<double, dam_max_cells + 1>> rows;
    for (const DamRunPair& r : runs_) {
      const DamSoilParams soil = dam_soil(r.eroding.scene);
      const std::vector<double>& h = r.eroding.at("head_drop");
      const double k0 = soil.permeability.initial_m_s;
      for (std::size_t k = first_row; k < h.size(); ++k) {
        if (!(h[k] > 0.0)) continue;
        std::array<double, dam_max_cells + 1> row{};
        std::array<double, dam_max_cells> k_i{};
        for (std::size_t i = 0; i < kept.size(); ++i) {
          const double fc = series(r.eroding, "fines_content", kept[i])[k];
          k_i[i] = permeability(soil.permeability, porosity_of(soil, fc), fc, soil.initial_porosity, soil.initial_fines_content);
          row[i] = k0 / k_i[i] - 1.0;
        }
        for (std::size_t j = 0; j < kept.size(); ++j) {
          const double g = series(r.eroding, "gradient", kept[j])[k];
          if (!(g > 0.0)) continue;
          row[dam_max_cells] = m.cells[j].gradient_per_head * h[k] * k0 / (k_i[j] * g) - 1.0;
          rows.push_back(row);
        }
      }
    }
    Eigen::MatrixXd A(rows.size(), kept.size());
    Eigen::VectorXd b(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      for (std::size_t i = 0; i < kept.size(); ++i) A(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = rows[k][i];
      b[static_cast<Eigen::Index>(k)] = rows[k][dam_max_cells];
    }
    Eigen::VectorXd rho = solve_least_squares(A, b, true);
    if (rho.sum() > 1.0) rho /= rho.sum();  // the model's bound: the cells hold at most the whole path
    for (std::size_t i = 0; i < kept.size(); ++i) m.cells[i].resistance_share = rho[static_cast<Eigen::Index>(i)];
  }

  double fines_misfit(const DamModelParams& m, const std::vector<int>& kept) const {
    double sum = 0.0;
    for (const DamRunPair& r : runs_) {
      const std::vector<DamOutput> out = simulate(m, settings_, r.eroding);
      for (std::size_t i = 0; i < kept.size(); ++i) {
        const std::vector<double>& fem = series(r.eroding, "fines_content", kept[i]);
        for (std::size_t k = first_row; k < out.size(); ++k) sum += std::pow(out[k].cell_fines_content[i] - fem[k], 2);
      }
    }
    return sum;
  }

  // Golden-section search of log(scale) in [log 0.02, log 50].
  double fit_erosion_scale(DamModelParams m, const std::vector<int>& kept) const {
    auto misfit = [&](double log_scale) {
      m.erosion_scale = std::exp(log_scale);
      return fines_misfit(m, kept);
    };
    double a = std::log(0.02), b = std::log(50.0);
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = misfit(c), fd = misfit(d);
    for (int k = 0; k < 30; ++k) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - ratio * (b - a);
        fc = misfit(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + ratio * (b - a);
        fd = misfit(d);
      }
    }
    return std::exp(0.5 * (a + b));
  }

  // The resistance shares and the erosion scale together against the cells' f_c (BOBYQA from
  // the least-squares start): the shares drive the flux the model's own erosion feeds back on.
  void refine_erosion(DamModelParams& m, const std::vector<int>& kept) const {
    const std::size_t n = kept.size() + 1;
    std::vector<double> x(n), lower(n, 0.0), upper(n, 1.0);
    for (std::size_t i = 0; i < kept.size(); ++i) x[i] = m.cells[i].resistance_share;
    x[kept.size()] = std::log(m.erosion_scale);
    lower[kept.size()] = std::log(0.02);
    upper[kept.size()] = std::log(50.0);
    struct Context {
      const DamFitter* fitter;
      DamModelParams model;
      const std::vector<int>* kept;
    } context{this, m, &kept};
    auto objective = [](unsigned count, const double* v, double*, void* data) {
      Context& c = *static_cast<Context*>(data);
      double shares = 0.0;
      for (unsigned i = 0; i + 1 < count; ++i) shares += v[i];
      const double scale = shares > 1.0 ? 1.0 / shares : 1.0;  // the model's bound: at most the whole path
      for (unsigned i = 0; i + 1 < count; ++i) c.model.cells[i].resistance_share = v[i] * scale;
      c.model.erosion_scale = std::exp(v[count - 1]);
      return c.fitter->fines_misfit(c.model, *c.kept);
    };
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(n));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, objective, &context);
    nlopt_set_xtol_rel(opt, 1e-6);
    nlopt_set_maxeval(opt, 400);
    double best = 0.0;
    const nlopt_result result = nlopt_optimize(opt, x.data(), &best);
    nlopt_destroy(opt);
    if (result < 0) return;  // keep the least-squares start
    objective(static_cast<unsigned>(n), x.data(), nullptr, &context);
    m = context.model;
  }

  CellTrajectories trajectories(const DamModelParams& m, std::size_t cells) const {
    CellTrajectories t;
    for (const DamRunPair& r : runs_) {
      const std::vector<DamOutput> out = simulate(m, settings_, r.eroding);
      const DamSoilParams soil = dam_soil(r.eroding.scene);
      std::vector<std::vector<double>> v(cells), d(cells), loss(cells), fines(cells);
      for (const DamOutput& o : out) {
        for (std::size_t i = 0; i < cells; ++i) {
          v[i].push_back(o.cell_volumetric_strain[i]);
          d[i].push_back(o.cell_shear_strain[i]);
          fines[i].push_back(o.cell_fines_content[i]);
          loss[i].push_back((1.0 - soil.initial_porosity) * soil.initial_fines_content -
                            (1.0 - o.cell_porosity[i]) * o.cell_fines_content[i]);
        }
      }
      t.volumetric.push_back(v);
      t.shear.push_back(d);
      t.loss.push_back(loss);
      t.fines.push_back(fines);
    }
    return t;
  }

  // The erosion's share of displacement `what` at point j: weights on the lagged strains.
  Eigen::VectorXd share_weights(const CellTrajectories& t, const std::vector<int>& cells, const std::string& what,
                                const std::string& point, double tau_s, double* misfit) const {
    std::vector<std::vector<double>> rows;
    std::vector<double> b;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const std::vector<double>& with = runs_[r].eroding.at(what + "_" + point);
      const std::vector<double>& without = runs_[r].consolidating.at(what + "_" + point);
      std::vector<std::vector<double>> features;
      for (const int c : cells) {
        features.push_back(lagged(t.volumetric[r][static_cast<std::size_t>(c)], units::day, tau_s));
        features.push_back(lagged(t.shear[r][static_cast<std::size_t>(c)], units::day, tau_s));
      }
      for (std::size_t k = first_row; k < with.size(); ++k) {
        std::vector<double> row;
        for (const std::vector<double>& f : features) row.push_back(f[k]);
        rows.push_back(row);
        b.push_back(with[k] - without[k]);
      }
    }
    Eigen::MatrixXd A(rows.size(), 2 * cells.size());
    Eigen::VectorXd y(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      for (std::size_t i = 0; i < rows[k].size(); ++i) A(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = rows[k][i];
      y[static_cast<Eigen::Index>(k)] = b[k];
    }
    // Settlement from compaction and shear below a point is downward: its weights are not
    // negative (unbounded ones trade the cells against each other and overshoot held-out runs).
    const Eigen::VectorXd w = solve_least_squares(A, y, what == "settlement");
    if (misfit) *misfit = (A * w - y).squaredNorm() / std::max(y.squaredNorm(), 1e-300);
    return w;
  }

  double settlement_misfit(const CellTrajectories& t, const std::vector<int>& cells) const {
    double sum = 0.0;
    for (const char* point : {"crest", "slope_toe"}) {
      double m = 0.0;
      share_weights(t, cells, "settlement", point, 0.0, &m);
      sum += m;
    }
    return sum;
  }

  // The points' factors, the lags and the cells' areas, from the model's own cell trajectories.
  void fit_points(DamModelParams& m, const std::vector<int>& kept) const {
    const CellTrajectories t = trajectories(m, kept.size());
    std::vector<int> own(kept.size());
    for (std::size_t i = 0; i < own.size(); ++i) own[i] = static_cast<int>(i);
    // The strains' lag: the grid value with the least misfit of both displacements.
    double best_misfit = HUGE_VAL;
    for (const double tau_d : {0.0, 1.0, 3.0, 10.0, 30.0}) {
      double sum = 0.0;
      for (const std::string& point : dam_monitored_points) {
        double s = 0.0;
        share_weights(t, own, "settlement", point, tau_d * units::day, &s);
        sum += s;
      }
      if (sum < best_misfit) {
        best_misfit = sum;
        m.strain_lag_s = tau_d * units::day;
      }
    }
    m.point_count = static_cast<int>(dam_monitored_points.size());
    double best_head_misfit = HUGE_VAL;
    for (const double tau_d : {0.0, 0.1, 0.3, 1.0, 3.0, 10.0}) {
      double sum = 0.0;
      for (const std::string& point : dam_monitored_points) sum += head_share(point, tau_d * units::day, "settlement").second;
      if (sum < best_head_misfit) {
        best_head_misfit = sum;
        m.head_lag_s = tau_d * units::day;
      }
    }
    for (std::size_t j = 0; j < dam_monitored_points.size(); ++j) {
      const std::string& point = dam_monitored_points[j];
      DamPointParams& p = m.points[j];
      p.settlement_per_head = head_share(point, m.head_lag_s, "settlement").first;
      p.displacement_per_head = head_share(point, m.head_lag_s, "horizontal_displacement").first;
      p.piezometer_per_head = head_share(point, 0.0, "piezometer_head").first;
      const Eigen::VectorXd ws = share_weights(t, own, "settlement", point, m.strain_lag_s, nullptr);
      const Eigen::VectorXd wd = share_weights(t, own, "horizontal_displacement", point, m.strain_lag_s, nullptr);
      for (std::size_t i = 0; i < kept.size(); ++i) {
        p.settlement_per_volumetric_strain[i] = ws[static_cast<Eigen::Index>(2 * i)];
        p.settlement_per_shear_strain[i] = ws[static_cast<Eigen::Index>(2 * i + 1)];
        p.displacement_per_volumetric_strain[i] = wd[static_cast<Eigen::Index>(2 * i)];
        p.displacement_per_shear_strain[i] = wd[static_cast<Eigen::Index>(2 * i + 1)];
      }
      p.fines_cell = closest_fines_cell(t, point, kept.size());
    }
    fit_areas(m, t);
  }

  // {factor, relative misfit} of runs without erosion: what = factor * lagged head.
  std::pair<double, double> head_share(const std::string& point, double tau_s, const std::string& what) const {
    double xy = 0.0, xx = 0.0, yy = 0.0;
    for (const DamRunPair& r : runs_) {
      const std::vector<double> h = lagged(r.consolidating.at("head_drop"), units::day, tau_s);
      const std::vector<double>& y = r.consolidating.at(what + "_" + point);
      for (std::size_t k = first_row; k < y.size(); ++k) {
        xy += h[k] * y[k];
        xx += h[k] * h[k];
        yy += y[k] * y[k];
      }
    }
    const double factor = xy / xx;
    return {factor, (yy - factor * xy) / std::max(yy, 1e-300)};
  }

  int closest_fines_cell(const CellTrajectories& t, const std::string& point, std::size_t cells) const {
    int best = -1;
    double best_misfit = HUGE_VAL;
    for (std::size_t i = 0; i < cells; ++i) {
      double sum = 0.0;
      for (std::size_t r = 0; r < runs_.size(); ++r) {
        const std::vector<double>& fem = runs_[r].eroding.at("fines_content_" + point);
        for (std::size_t k = first_row; k < fem.size(); ++k) sum += std::pow(t.fines[r][i][k] - fem[k], 2);
      }
      if (sum < best_misfit) {
        best_misfit = sum;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  // fem_ref's eroded fraction times the section's fines = sum_i area_i loss_i.
  void fit_areas(DamModelParams& m, const CellTrajectories& t) const {
    std::vector<std::vector<double>> rows;
    std::vector<double> b;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const std::vector<double>& eroded = runs_[r].eroding.at("eroded_fraction");
      const double total = dam_section_fines_m2(runs_[r].eroding.scene);
      for (std::size_t k = first_row; k < eroded.size(); ++k) {
        std::vector<double> row;
        for (int i = 0; i < m.cell_count; ++i) row.push_back(t.loss[r][static_cast<std::size_t>(i)][k]);
        rows.push_back(row);
        b.push_back(eroded[k] * total);
      }
    }
    Eigen::MatrixXd A(rows.size(), m.cell_count);
    Eigen::VectorXd y(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      for (int i = 0; i < m.cell_count; ++i) A(static_cast<Eigen::Index>(k), i) = rows[k][static_cast<std::size_t>(i)];
      y[static_cast<Eigen::Index>(k)] = b[k];
    }
    const Eigen::VectorXd area = solve_least_squares(A, y, true);
    for (int i = 0; i < m.cell_count; ++i) m.cells[static_cast<std::size_t>(i)].area_m2 = std::max(area[i], 1e-6);
  }

  const std::vector<DamRunPair>& runs_;
  std::vector<std::string> names_;
  DamSettings settings_;
};

}  // namespace

DamFit fit_dam(const std::vector<DamRunPair>& training, int cells) { return DamFitter(training).fit(cells); }

DamPrediction predict_dam_run(const DamFit& fit, const DamRun& run) {
  const auto start = std::chrono::steady_clock::now();
  DamPrediction p;
  p.outputs = simulate(fit.model, fit.settings, run);
  p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

}  // namespace suffusion::training
