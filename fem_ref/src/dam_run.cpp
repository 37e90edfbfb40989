#include "suffusion/fem/dam_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numeric>
#include <ostream>

#include "suffusion/common/format.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/fem/critical_state_skeleton.hpp"
#include "suffusion/fem/dam_checkpoint.hpp"
#include "suffusion/fem/dam_metrics.hpp"
#include "suffusion/fem/xdmf_output.hpp"
#include "suffusion/predictor.h"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/critical_state_tensor.hpp"
#include "suffusion/fem/shape_functions.hpp"

namespace suffusion::fem {

namespace {

std::vector<SeriesSpec> dam_series(const FemScene& scene) {
  std::vector<SeriesSpec> series{{"head_drop", "m", "the head drop at the seepage point (the scene's history)"},
                                 {"discharge", "m^2/s", "water out through the seepage point, per metre of dam"}};
  for (const FemScene::WatchedPoint& p : scene.watched) {
    const std::string at = " at " + p.name;
    series.push_back({"settlement_" + p.name, "m", "downward displacement" + at + " since the undrained start"});
    series.push_back({"horizontal_displacement_" + p.name, "m",
                      "displacement away from the symmetry plane" + at + " since the undrained start"});
    series.push_back({"piezometer_head_" + p.name, "m", "excess pore pressure" + at + " over rho_f g (below 0: drawn down)"});
    series.push_back({"fines_content_" + p.name, "-", "f_c" + at + ": its mean within output.watch_radius"});
    series.push_back({"gradient_" + p.name, "-", "|q| / k" + at + ": its mean within output.watch_radius"});
    series.push_back({"mean_stress_" + p.name, "Pa", "p' (compression positive)" + at + ": its mean within output.watch_radius"});
    series.push_back({"deviatoric_stress_" + p.name, "Pa", "q" + at + ": its mean within output.watch_radius"});
  }
  series.push_back({"eroded_fraction", "-", "fines detached from the skeleton over the initial fines"});
  series.push_back({"discharged_fraction", "-", "fines out through the seepage point over the initial fines"});
  series.push_back({"fines_budget_error", "-", "(attached + fluidised + discharged - initial) / initial"});
  series.push_back({"dt", "s", "time step"});
  series.push_back({"newton_iterations", "-", "Newton iterations of the step (linear solves)"});
  series.push_back({"factorisations", "-", "of the Jacobian in the step (its other solves by GMRES)"});
  series.push_back({"krylov_iterations", "-", "GMRES iterations of the step"});
  series.push_back({"step_wall_s", "s", "wall time of the step, failed tries included"});
  return series;
}

// The soil around a watched point: area-weighted means of its Gauss points' state.
struct SoilMeans {
  double fines_content = 0.0, gradient = 0.0, mean_stress_Pa = 0.0, deviatoric_stress_Pa = 0.0;
};

class DamRun {
 public:
  DamRun(const FemScene& scene, const DamRunOptions& options, std::ostream& out, std::ostream& progress_out)
      : scene_(scene),
        options_(options),
        out_(out),
        progress_out_(progress_out),
        file_(options.run_file.empty() ? scene.run_file : options.run_file),
        model_(dam_model_mesh(scene), dam_material(scene), static_cast<int>(scene.threads)),
        sites_(corner_sites(model_.mesh())),
        writer_(open_writer()) {
    set_up_dam(scene_, model_);
    for (const char* point : outline_points) {
      outline_.push_back(nearest_corner(model_.mesh(), model_.mesh().node_group(point).front()));
    }
    watched_ = watched_nodes(scene_, model_.mesh());
    for (const int node : watched_) {
      watched_corner_.push_back(nearest_corner(model_.mesh(), node));
      watched_soil_.push_back(soil_near(model_.mesh(), node_m(node), scene_.watch_radius_m));
    }
  }

  DamRunResult run() {
    out_ << "mesh         " << model_.mesh().element_count() << " elements, " << model_.mesh().node_count()
         << " nodes, " << model_.dofs().equations() << " equations" << std::endl;  // before a long first step
    dt_s_ = scene_.initial_step_s;
    if (options_.resume) {
      resume();
    } else {
      model_.step(0.0);  // the undrained response to the head difference: the reference state
      reference_ = model_.unknowns();
      append_row(0.0, {}, 0.0);
      commit();
    }
    Progress progress("fem " + scene_.name, scene_.duration_s / units::day, "d", options_.progress, progress_out_);
    const auto start = std::chrono::steady_clock::now();
    // The steps land on the output days and on the head history's corners.
    std::vector<double> stops = scene_.output_times_s;
    for (const double t : scene_.head_drop_m.x) {
      if (t > 0.0 && t < scene_.duration_s) stops.push_back(t);
    }
    stops.push_back(scene_.duration_s);
    std::sort(stops.begin(), stops.end());
    stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
    for (const double stop : stops) {
      if (stop <= model_.time_s()) continue;
      step_start_ = std::chrono::steady_clock::now();  // the stretch's first step starts here
      try {
        dt_s_ = advance(model_, stop, dt_s_, steps(), newton_settings(), [&](const ErosionStepReport& report, double dt, double next_dt) {
          const auto now = std::chrono::steady_clock::now();
          const double step_wall_s = std::chrono::duration<double>(now - step_start_).count();
          step_start_ = now;
          dt_s_ = next_dt;
          if (writer_.rows() >= static_cast<std::uint64_t>(scene_.max_steps)) {
            throw std::runtime_error("fem " + scene_.name + ": " + std::to_string(scene_.max_steps) +
                                     " steps (time.max_steps) taken by day " +
                                     format_number(model_.time_s() / units::day) +
                                     "; raise time.max_steps or time.min_step");
          }
          append_row(dt, report, step_wall_s);
          if (++steps_since_commit_ >= scene_.checkpoint_steps) commit();
          progress.update(model_.time_s() / units::day);
        }, [this](double step_end_s) {
          model_.prescribe_pressure("seepage", seepage_pressure_Pa(scene_, model_.material(), step_end_s));
        });
      } catch (const StepFailure&) {
        keep_last_converged_state();
        throw;
      }
      commit();
      if (std::find(scene_.output_times_s.begin(), scene_.output_times_s.end(), stop) != scene_.output_times_s.end()) {
        write_fields();
      }
    }
    progress.finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_summary(wall_s);
    writer_.close();
    return result();
  }

 private:
  const Eigen::Vector2d& node_m(int node) const { return model_.mesh().nodes_m[static_cast<std::size_t>(node)]; }

  RunWriter open_writer() {
    const RunInfo info{"fem_ref", std::string(suffusion_version()) + " FEM (five-field seepage-erosion, Q8/Q4)",
                       scene_.name, scene_.scene_toml, 0, scene_.threads};
    std::filesystem::create_directories(std::filesystem::absolute(file_).parent_path());
    if (options_.resume) return RunWriter(file_, info, dam_series(scene_), RunWriter::ResumeAtCheckpoint{});
    RunWriterOptions w;
    w.overwrite = true;
    return RunWriter(file_, info, dam_series(scene_), w);
  }

  // A step of a large mesh can take minutes: after 30 s in one step, a line per Newton
  // iteration (at most one each 30 s) says how far it is.
  ErosionNewtonSettings newton_settings() {
    ErosionNewtonSettings newton;
    if (options_.progress == ProgressStyle::quiet) return newton;
    newton.on_iteration = [this, tolerance = newton.relative_tolerance](int iteration, double residual) {
      const auto now = std::chrono::steady_clock::now();
      auto since = [&](std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(now - t).count(); };
      if (since(step_start_) < 30.0 || since(last_iteration_note_) < 30.0) return;
      last_iteration_note_ = now;
      progress_out_ << "fem " << scene_.name << ": step from t = " << model_.time_s() / units::day << " d, Newton iteration "
                    << iteration << ", residual " << residual << " of its scale (converged at " << tolerance << ")"
                    << std::endl;
    };
    return newton;
  }

  AdaptiveStepSettings steps() const {
    AdaptiveStepSettings a;
    a.initial_dt_s = scene_.initial_step_s;
    a.min_dt_s = scene_.min_step_s;
    a.max_dt_s = scene_.max_step_s;
    return a;
  }

  void resume() {
    const std::optional<Checkpoint>& c = writer_.checkpoint();
    const DamRunState state = dam_run_state(*c);
    model_.restore(c->time_s, state.unknowns, state.discharged_m2);
    reference_ = state.reference;
    dt_s_ = state.dt_s;
    model_.restore_point_history(state.point_history, state.failed_points);
    step_ = c->step;
    out_ << "resumed      at t = " << model_.time_s() / units::day << " d\n";
  }

  void commit() {
    const DamRunState state{model_.unknowns(), reference_,           model_.fines().discharged_m2,
                            dt_s_,             model_.point_history(), model_.failed_points()};
    writer_.commit(dam_checkpoint(state, step_, model_.time_s()));
    steps_since_commit_ = 0;
    model_.forget_factorisation();  // a run resumed from here starts with a fresh one
  }

  double fines_content(int node) const {
    const NodeSite& site = sites_[static_cast<std::size_t>(node)];
    return model_.point_fields(site.element, site.xi).fines_content;
  }
  SoilMeans soil_means(const std::vector<SoilPoint>& soil) const {
    SoilMeans sum;
    double area = 0.0;
    for (const SoilPoint& p : soil) {
      const ErosionPointFields f = model_.point_fields(p.element, p.xi);
      const PointStressState stress = model_.effective_stress(p.element, nearest_gauss_point(3, p.xi));
      const StressInvariants pq = invariants(compression_tensor(stress.in_plane_Pa, stress.out_of_plane_Pa));
      sum.fines_content += p.area_m2 * f.fines_content;
      sum.gradient += p.area_m2 * f.flux_m_s / f.permeability_m_s;
      sum.mean_stress_Pa += p.area_m2 * pq.mean_stress_Pa;
      sum.deviatoric_stress_Pa += p.area_m2 * pq.deviatoric_stress_Pa;
      area += p.area_m2;
    }
    return {sum.fines_content / area, sum.gradient / area, sum.mean_stress_Pa / area, sum.deviatoric_stress_Pa / area};
  }
  // The water leaving through the seepage point's sides (the bottom: outward normal -y), with
  // the flux linear between their corners.
  double discharge_m2_s() const {
    double q = 0.0;
    for (const Edge& e : model_.mesh().edge_group("seepage")) {
      const std::array<int, 3> n = model_.mesh().edge_nodes(e);
      const double length_m = (node_m(n[2]) - node_m(n[0])).norm();
      q -= 0.5 * length_m * (model_.value(n[0], flux_y) + model_.value(n[2], flux_y));
    }
    return q;
  }
  double displacement_since_start_m(int node, int component) const {
    const int dof = model_.dofs().displacement(node, component);
    return model_.unknowns()[dof] - reference_[dof];
  }
  void append_row(double dt, const ErosionStepReport& report, double step_wall_s) {
    ++step_;
    const double unit_weight = scene_.fluid_density_kg_m3 * model_.material().gravity_m_s2;
    std::vector<double> row{scene_.head_drop_m.at(model_.time_s()), discharge_m2_s()};
    for (std::size_t k = 0; k < watched_.size(); ++k) {
      const SoilMeans soil = soil_means(watched_soil_[k]);
      row.push_back(-displacement_since_start_m(watched_[k], 1));
      row.push_back(displacement_since_start_m(watched_[k], 0));
      row.push_back(model_.value(watched_corner_[k], pore_pressure) / unit_weight);
      row.push_back(soil.fines_content);
      row.push_back(soil.gradient);
      row.push_back(soil.mean_stress_Pa);
      row.push_back(soil.deviatoric_stress_Pa);
    }
    const FinesBudget b = model_.fines();
    row.push_back(1.0 - b.attached_m2 / b.initial_m2);
    row.push_back(b.discharged_m2 / b.initial_m2);
    row.push_back(b.relative_error());
    row.push_back(dt);
    row.push_back(report.iterations);
    row.push_back(report.factorisations);
    row.push_back(report.krylov_iterations);
    row.push_back(step_wall_s);
    writer_.append(model_.time_s(), row);
  }

  // At an output day: the fields file, and the summaries of the day read from it.
  void write_fields() {
    const int day = static_cast<int>(std::lround(model_.time_s() / units::day));
    const CornerFields fields = write_field_file(fields_path(day));
    out_ << "fields       day " << day << ": " << fields_path(day).string() << '\n';
    last_fines_ = fields.fines;
    summarise_eroded_zone(day, fields.fines);
    if (!last_plastic_shear_.empty()) summarise_shear_growth(day, fields.plastic_shear, fields.fines);
    summarise_shear_paths(day, fields.plastic_shear, fields.fines);
    last_plastic_shear_ = fields.plastic_shear;
  }

  // A step that cannot be taken ends the run: the last converged state is checkpointed (a
  // resume, with a smaller time.min_step say, goes on from it) and its fields written to
  // RUN-last.xdmf, to see what the soil did.
  void keep_last_converged_state() {
    commit();
    std::filesystem::path path = file_;
    path.replace_filename(path.stem().string() + "-last.xdmf");
    write_field_file(path);
    out_ << "fields       the last converged state, day " << model_.time_s() / units::day << ": " << path.string()
         << std::endl;
  }

  struct CornerFields {
    std::vector<double> fines, plastic_shear;  // per node, at the corner nodes
  };
  CornerFields write_field_file(const std::filesystem::path& path) const {
    const Mesh& mesh = model_.mesh();
    const std::size_t nodes = mesh.node_count();
    const std::vector<bool> corner = mesh.corner_nodes();
    std::vector<double> displacement(2 * nodes), pressure(nodes), porosity_n(nodes), concentration_n(nodes),
        fines(nodes), flux_x_n(nodes), flux_y_n(nodes), shear(nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      const int node = static_cast<int>(n);
      for (int c = 0; c < 2; ++c) displacement[2 * n + static_cast<std::size_t>(c)] = displacement_since_start_m(node, c);
      if (!corner[n]) continue;
      pressure[n] = model_.value(node, pore_pressure);
      porosity_n[n] = model_.value(node, porosity);
      concentration_n[n] = model_.value(node, concentration);
      flux_x_n[n] = model_.value(node, flux_x);
      flux_y_n[n] = model_.value(node, flux_y);
      fines[n] = fines_content(node);
    }
    std::vector<double> suffusion_shear(nodes), plastic_shear(nodes), strength(nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      if (!corner[n]) continue;
      const NodeSite& site = sites_[n];
      const int g = nearest_gauss_point(3, site.xi);
      shear[n] = model_.shear_strain(site.element, site.xi, reference_);
      suffusion_shear[n] = model_.suffusion_shear_strain(site.element, g);
      plastic_shear[n] = model_.plastic_shear_strain(site.element, g);
      const PointStressState stress = model_.effective_stress(site.element, g);
      const ErosionPointFields f = model_.point_fields(site.element, gauss_square(3)[static_cast<std::size_t>(g)].xi);
      strength[n] = mobilised_strength(scene_.critical_state, compression_tensor(stress.in_plane_Pa, stress.out_of_plane_Pa),
                                       f.porosity / (1.0 - f.porosity), f.fines_content,
                                       model_.material().minimum_mean_stress_Pa);
    }
    auto mid = [&](std::vector<double> v) { return complete_at_mid_side_nodes(mesh, std::move(v)); };
    flux_x_n = mid(std::move(flux_x_n));
    flux_y_n = mid(std::move(flux_y_n));
    std::vector<double> flux(2 * nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      flux[2 * n] = flux_x_n[n];
      flux[2 * n + 1] = flux_y_n[n];
    }
    XdmfWriter writer(path, mesh);
    writer.write(model_.time_s(), {{"displacement", 2, displacement},
                                   {"pore_pressure", 1, mid(pressure)},
                                   {"porosity", 1, mid(porosity_n)},
                                   {"fines_content", 1, mid(fines)},
                                   {"concentration", 1, mid(concentration_n)},
                                   {"flux", 2, flux},
                                   {"shear_strain", 1, mid(shear)},
                                   {"suffusion_shear_strain", 1, mid(suffusion_shear)},
                                   {"plastic_shear_strain", 1, mid(plastic_shear)},
                                   {"mobilised_strength", 1, mid(strength)}});
    return {fines, plastic_shear};
  }

  double eroded_level() const { return fem::eroded_level(scene_.initial_fines_content, scene_.residual_fines_content); }
  const Eigen::Vector2d& seepage_point_m() const { return node_m(outline_[seepage_point]); }

  // The mean plastic shear strain of the corner nodes within 1 m of the straight path from the
  // seepage point to the slope crest (toe), over its mean in the eroded zone.
  void summarise_shear_paths(int day, const std::vector<double>& shear, const std::vector<double>& fines) {
    for (std::size_t k = 0; k < 2; ++k) {
      const double ratio = path_ratio(model_.mesh(), shear, fines, eroded_level(), seepage_point_m(), node_m(outline_[k]));
      writer_.write_summary(std::string("shear_path_ratio_") + outline_keys[k] + "_day" + std::to_string(day), ratio, "-",
                            "mean plastic shear strain within 1 m of the path from the seepage point to the node, over its mean in the eroded zone");
    }
  }

  // Where the plastic shear strain grew since the last output day: its mean within 2.5 m of the
  // slope toe and of the slope crest over its mean in the eroded zone (corner nodes). Above 1 the
  // growth concentrates there. Not written for the first output day of a process (a resumed run
  // starts without the last day's field).
  void summarise_shear_growth(int day, const std::vector<double>& shear, const std::vector<double>& fines) {
    std::vector<double> growth(shear.size());
    for (std::size_t n = 0; n < shear.size(); ++n) growth[n] = shear[n] - last_plastic_shear_[n];
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector2d& site = node_m(outline_[k]);
      const double ratio = ratio_to_eroded_zone(model_.mesh(), growth, fines, eroded_level(),
                                                [&](const Eigen::Vector2d& x) { return (x - site).norm() <= 2.5; });
      writer_.write_summary(std::string("shear_growth_ratio_") + outline_keys[k] + "_day" + std::to_string(day), ratio, "-",
                            "mean plastic shear-strain growth since the last output day within 2.5 m of the node, over its mean in the eroded zone");
    }
  }

  void summarise_eroded_zone(int day, const std::vector<double>& fines) {
    const ErodedZone zone = eroded_zone(model_.mesh(), fines, eroded_level(), seepage_point_m());
    const std::string d = "_day" + std::to_string(day);
    writer_.write_summary("eroded_node_share" + d, zone.node_share, "-",
                          "corner nodes with f_c below f_c0 - (f_c0 - f_rhs)/4, over all corner nodes");
    writer_.write_summary("eroded_zone_reach" + d, zone.reach_m, "m",
                          "largest distance of such a node from the seepage point");
  }

  std::filesystem::path fields_path(int day) const {
    std::filesystem::path p = file_;
    return p.replace_filename(p.stem().string() + "-day" + std::to_string(day) + ".xdmf");
  }

  void write_summary(double wall_s) {
    const FinesBudget b = model_.fines();
    // Does the displacement lag the fines loss? The days to 90 % of each's change at the end.
    const std::vector<double>& t = writer_.values("t");
    for (std::size_t k = 0; k < watched_.size(); ++k) {
      const std::string& name = scene_.watched[k].name;
      writer_.write_summary("distance_to_seepage_point_" + name, (node_m(watched_[k]) - seepage_point_m()).norm(), "m",
                            "distance of the watched node from the seepage point");
      writer_.write_summary("t90_fines_loss_" + name, time_to_fraction(t, writer_.values("fines_content_" + name), 0.9) / units::day,
                            "d", "time to 90 % of the final fines loss at the node");
      writer_.write_summary("t90_settlement_" + name, time_to_fraction(t, writer_.values("settlement_" + name), 0.9) / units::day,
                            "d", "time to 90 % of the final settlement at the node");
    }
    writer_.write_summary("eroded_fraction", 1.0 - b.attached_m2 / b.initial_m2, "-",
                          "fines detached from the skeleton at the end, over the initial fines");
    writer_.write_summary("discharged_fraction", b.discharged_m2 / b.initial_m2, "-",
                          "fines out through the seepage point at the end, over the initial fines");
    writer_.write_summary("fines_budget_error", b.relative_error(), "-", "relative error of the fines budget");
    writer_.write_summary("failed_points", static_cast<double>(model_.failed_points()), "-",
                          "Gauss-point updates at or beyond the peak strength: no suffusion strain applied, and with "
                          "the critical-state skeleton the stress held to the strength");
    writer_.write_summary("elements", static_cast<double>(model_.mesh().element_count()), "-", "mesh elements");
    writer_.write_summary("equations", model_.dofs().equations(), "-", "free equations");
    writer_.write_summary("wall_seconds_stepping", wall_s, "s", "wall time of the time steps of this process");
    const std::vector<double>& step_wall = writer_.values("step_wall_s");
    const double all_steps_s = std::accumulate(step_wall.begin(), step_wall.end(), 0.0);
    writer_.write_summary("wall_seconds_all_steps", all_steps_s, "s",
                          "wall time of every step of the run, over all its processes when resumed");
    out_ << std::setprecision(4) << "eroded       " << 100.0 * (1.0 - b.attached_m2 / b.initial_m2)
         << " % of the fines; discharged " << 100.0 * b.discharged_m2 / b.initial_m2 << " %; budget error "
         << b.relative_error() << "\nwall time    " << wall_s << " s (the steps of the whole run, resumed parts included: " << all_steps_s
         << " s)\n";
  }

  DamRunResult result() const {
    DamRunResult r;
    r.run_file = file_;
    r.t_s = writer_.values("t");
    for (const FemScene::WatchedPoint& p : scene_.watched) {
      r.watched.push_back(p.name);
      r.fines_content.push_back(writer_.values("fines_content_" + p.name));
      r.settlement_m.push_back(writer_.values("settlement_" + p.name));
    }
    if (last_fines_.empty()) return r;
    const Mesh& mesh = model_.mesh();
    const std::vector<bool> corner = mesh.corner_nodes();
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (!corner[n]) continue;
      r.corner_x_m.push_back(mesh.nodes_m[n].x());
      r.corner_y_m.push_back(mesh.nodes_m[n].y());
      r.corner_fines_content.push_back(last_fines_[n]);
      r.corner_plastic_shear_strain.push_back(last_plastic_shear_[n]);
    }
    return r;
  }

  FemScene scene_;
  DamRunOptions options_;
  std::ostream& out_;
  std::ostream& progress_out_;
  std::string file_;
  ErosionModel model_;
  std::vector<NodeSite> sites_;
  RunWriter writer_;
  std::vector<int> outline_;         // the nodes of outline_points
  std::vector<int> watched_;         // the nodes of the scene's watched points
  std::vector<int> watched_corner_;  // their nearest corners (the pressure lives on corners)
  std::vector<std::vector<SoilPoint>> watched_soil_;  // per watched node, the soil its means are over
  Eigen::VectorXd reference_;  // the unknowns after the undrained start
  std::vector<double> last_fines_, last_plastic_shear_;  // of the last output day
  std::chrono::steady_clock::time_point step_start_, last_iteration_note_;
  double dt_s_ = 0.0;
  std::int64_t step_ = 0;
  std::int64_t steps_since_commit_ = 0;
};

}  // namespace

DamRunResult run_dam(const FemScene& scene, const DamRunOptions& options, std::ostream& out, std::ostream& progress_out) {
  return DamRun(scene, options, out, progress_out).run();
}

}  // namespace suffusion::fem
