#include "fem_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <numeric>
#include <ostream>

#include "chart.hpp"
#include "commands.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/fem/assembly.hpp"
#include "suffusion/fem/block_mesh.hpp"
#include "suffusion/fem/critical_state_skeleton.hpp"
#include "suffusion/fem/element_geometry.hpp"
#include "suffusion/fem/erosion_model.hpp"
#include "suffusion/fem/xdmf_output.hpp"
#include "suffusion/predictor/conventions.hpp"
#include "suffusion/predictor/critical_state_tensor.hpp"

namespace suffusion::cli {

namespace {

using fem::ErosionModel;

// The nodes whose series the run file keeps (thesis Fig 7.5).
const char* const watched_points[] = {"slope crest", "slope toe", "seepage point"};
const char* const watched_keys[] = {"slope_crest", "slope_toe", "seepage_point"};

// The first time [s] at which a series has gone `fraction` of the way from its first value to
// its last (linear between rows); NaN for a series that does not change.
double time_to_fraction(const std::vector<double>& t_s, const std::vector<double>& v, double fraction) {
  const double change = v.back() - v.front();
  if (change == 0.0) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double now = (v[k] - v.front()) / change;
    if (now < fraction) continue;
    const double before = (v[k - 1] - v.front()) / change;
    return t_s[k - 1] + (fraction - before) / (now - before) * (t_s[k] - t_s[k - 1]);
  }
  return t_s.back();
}

fem::ErosionMaterial erosion_material(const FemScene& s) {
  fem::ErosionMaterial m;
  m.skeleton = {s.young_modulus_Pa, s.poisson_ratio};
  m.permeability = {s.permeability_law == "porosity" ? PermeabilityLaw::porosity : PermeabilityLaw::fines_content,
                    s.permeability_m_s, s.pore_geometry_index, s.porosity_exponent, s.solid_fraction_exponent};
  m.erosion = {s.rate_coefficient, s.velocity_exponent, s.stress_exponent, s.reference_stress_Pa,
               s.residual_fines_content};
  m.initial_porosity = s.initial_porosity;
  m.initial_fines_content = s.initial_fines_content;
  m.solid_density_kg_m3 = s.solid_density_kg_m3;
  m.fluid_density_kg_m3 = s.fluid_density_kg_m3;
  m.fines_dispersion_m2_s = s.fines_dispersion_m2_s;
  m.dispersivity_m = s.dispersivity_m;
  return m;
}

fem::DamMeshSpec dam_spec(const FemScene& s) {
  fem::DamMeshSpec spec;
  spec.length_m = s.length_m;
  spec.foundation_height_m = s.foundation_height_m;
  spec.dam_height_m = s.dam_height_m;
  spec.crest_half_width_m = s.crest_half_width_m;
  spec.slope_run_per_rise = s.slope_run_per_rise;
  spec.seepage_point_x_m = 0.5 * s.seepage_width_m;
  spec.element_size_m = s.element_size_m;
  return spec;
}

// The dam mesh with the seepage point's groups: bottom nodes (and the sides between them)
// with x <= seepage.width.
fem::Mesh dam_model_mesh(const FemScene& s) {
  fem::Mesh mesh = fem::dam_mesh(dam_spec(s));
  auto inside = [&](int node) { return mesh.nodes_m[static_cast<std::size_t>(node)].x() <= s.seepage_width_m + 1e-9; };
  std::vector<int>& nodes = mesh.node_groups["seepage"];
  for (const int n : mesh.node_group("bottom")) {
    if (inside(n)) nodes.push_back(n);
  }
  std::vector<fem::Edge>& edges = mesh.edge_groups["seepage"];
  for (const fem::Edge& e : mesh.edge_group("bottom")) {
    const std::array<int, 3> ends = mesh.edge_nodes(e);
    if (inside(ends[0]) && inside(ends[2])) edges.push_back(e);
  }
  if (edges.empty()) throw BadInput("fem: seepage.width is narrower than the bottom elements; accepted at least one element side");
  return mesh;
}

// The constraints and loads of the dam on a model built from dam_model_mesh().
void set_up_dam(const FemScene& s, ErosionModel& model) {
  // Fixed and impermeable: symmetry plane (rollers), bottom, right side (thesis §7.4).
  model.fix_displacement("symmetry", 0);
  model.fix_displacement("right", 0);
  model.fix_displacement("bottom", 0);
  model.fix_displacement("bottom", 1);
  for (const char* surface : {"ground", "slope", "crest"}) model.fix_pressure(surface, 0.0);
  const double gravity = model.material().gravity_m_s2;
  model.fix_pressure("seepage", -s.fluid_density_kg_m3 * gravity * s.seepage_head_drop_m);
  model.set_fines_outflow("seepage");
  if (s.suffusion_strains) model.enable_suffusion_strains(thesis_table_7_1_critical_state());
  // Excess pore pressure: the skeleton carries its buoyant weight.
  const double buoyant_weight = (1.0 - s.initial_porosity) * (s.solid_density_kg_m3 - s.fluid_density_kg_m3) * gravity;
  model.add_body_force([buoyant_weight](const Eigen::Vector2d&) { return Eigen::Vector2d(0.0, -buoyant_weight); });
  const double k0 = s.lateral_stress_ratio;
  const fem::DamMeshSpec outline = dam_spec(s);
  model.set_initial_effective_stress([&outline, buoyant_weight, k0](const Eigen::Vector2d& x) {
    const double vertical = -buoyant_weight * (outline.surface_height_m(x.x()) - x.y());  // tension positive
    return fem::InitialStress{Eigen::Vector3d(k0 * vertical, vertical, 0.0), k0 * vertical};
  });
  if (s.critical_state_skeleton) model.enable_critical_state_skeleton(thesis_table_7_1_critical_state());
}

// An element with `node` as a corner, and the corner's reference point.
struct NodeSite {
  int element;
  Eigen::Vector2d xi;
};

std::vector<NodeSite> corner_sites(const fem::Mesh& mesh) {
  std::vector<NodeSite> sites(mesh.node_count(), NodeSite{-1, Eigen::Vector2d::Zero()});
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    for (std::size_t a = 0; a < 4; ++a) {
      NodeSite& site = sites[static_cast<std::size_t>(mesh.elements[e][a])];
      if (site.element < 0) site = {static_cast<int>(e), fem::reference_nodes()[a]};
    }
  }
  return sites;
}

// The corner node nearest to `node` (the fines content lives on corners).
int nearest_corner(const fem::Mesh& mesh, int node) {
  const std::vector<bool> corner = mesh.corner_nodes();
  const Eigen::Vector2d& x = mesh.nodes_m[static_cast<std::size_t>(node)];
  int best = -1;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    if (corner[n] && (best < 0 || (mesh.nodes_m[n] - x).squaredNorm() < (mesh.nodes_m[static_cast<std::size_t>(best)] - x).squaredNorm())) {
      best = static_cast<int>(n);
    }
  }
  return best;
}

// A Gauss point (element, reference coordinates) and the area it stands for (its weight
// times det J in the reference mesh).
struct SoilPoint {
  int element;
  Eigen::Vector2d xi;
  double area_m2;
};

// The Gauss points within radius_m of x, or the nearest one if none is.
std::vector<SoilPoint> soil_near(const fem::Mesh& mesh, const Eigen::Vector2d& x, double radius_m) {
  const std::vector<fem::QuadraturePoint>& points = fem::gauss_square(3);
  std::vector<SoilPoint> near;
  SoilPoint nearest{-1, Eigen::Vector2d::Zero(), 0.0};
  double nearest_m = HUGE_VAL;
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const fem::NodeCoordinates xe = fem::element_coordinates(mesh, static_cast<int>(e));
    for (std::size_t g = 0; g < points.size(); ++g) {
      const double distance_m = (fem::mapped_position(xe, points[g].xi) - x).norm();
      const SoilPoint p{static_cast<int>(e), points[g].xi, points[g].weight * fem::point_geometry(xe, points[g].xi).det_J};
      if (distance_m <= radius_m) near.push_back(p);
      if (distance_m < nearest_m) {
        nearest_m = distance_m;
        nearest = p;
      }
    }
  }
  if (near.empty()) near.push_back(nearest);
  return near;
}

std::vector<SeriesSpec> fem_series() {
  std::vector<SeriesSpec> series;
  for (const char* key : watched_keys) {
    series.push_back({std::string("fines_content_") + key, "-",
                      std::string("f_c at the ") + key + ": its mean within output.watch_radius"});
    series.push_back({std::string("settlement_") + key, "m", std::string("downward displacement at the ") + key +
                                                              " since the undrained start"});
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

class FemRun {
 public:
  FemRun(const FemScene& scene, const FemRunOptions& options, std::ostream& out)
      : scene_(scene),
        options_(options),
        out_(out),
        file_(options.run_file.empty() ? scene.run_file : options.run_file),
        model_(dam_model_mesh(scene), erosion_material(scene), static_cast<int>(scene.threads)),
        sites_(corner_sites(model_.mesh())),
        writer_(open_writer()) {
    set_up_dam(scene_, model_);
    for (const char* point : watched_points) {
      watched_.push_back(nearest_corner(model_.mesh(), model_.mesh().node_group(point).front()));
      watched_soil_.push_back(soil_near(model_.mesh(), model_.mesh().nodes_m[static_cast<std::size_t>(watched_.back())],
                                        scene_.watch_radius_m));
    }
  }

  void run() {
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
    Progress progress("fem " + scene_.name, scene_.duration_s / units::day, "d", options_.progress, std::cerr);
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> stops = scene_.output_times_s;
    stops.push_back(scene_.duration_s);
    for (const double stop : stops) {
      if (stop <= model_.time_s()) continue;
      step_start_ = std::chrono::steady_clock::now();  // the stretch's first step starts here
      try {
        dt_s_ = fem::advance(model_, stop, dt_s_, steps(), newton_settings(), [&](const fem::ErosionStepReport& report, double dt, double next_dt) {
          const auto now = std::chrono::steady_clock::now();
          const double step_wall_s = std::chrono::duration<double>(now - step_start_).count();
          step_start_ = now;
          dt_s_ = next_dt;
          append_row(dt, report, step_wall_s);
          if (++steps_since_commit_ >= scene_.checkpoint_steps) commit();
          progress.update(model_.time_s() / units::day);
        });
      } catch (const fem::StepFailure&) {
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
    draw_charts();
    out_ << "run file     " << file_ << '\n';
  }

 private:
  RunWriter open_writer() {
    const RunInfo info{"fem_ref", std::string(SUFFUSION_VERSION) + " FEM (five-field seepage-erosion, Q8/Q4)",
                       scene_.name, scene_.scene_toml, 0, scene_.threads};
    std::filesystem::create_directories(std::filesystem::absolute(file_).parent_path());
    if (options_.resume) return RunWriter(file_, info, fem_series(), RunWriter::ResumeAtCheckpoint{});
    RunWriterOptions w;
    w.overwrite = true;
    return RunWriter(file_, info, fem_series(), w);
  }

  // A step of a large mesh can take minutes: after 30 s in one step, a line per Newton
  // iteration (at most one each 30 s) says how far it is.
  fem::ErosionNewtonSettings newton_settings() {
    fem::ErosionNewtonSettings newton;
    if (options_.progress == ProgressStyle::quiet) return newton;
    newton.on_iteration = [this, tolerance = newton.relative_tolerance](int iteration, double residual) {
      const auto now = std::chrono::steady_clock::now();
      auto since = [&](std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(now - t).count(); };
      if (since(step_start_) < 30.0 || since(last_iteration_note_) < 30.0) return;
      last_iteration_note_ = now;
      std::cerr << "fem " << scene_.name << ": step from t = " << model_.time_s() / units::day << " d, Newton iteration "
                << iteration << ", residual " << residual << " of its scale (converged at " << tolerance << ")" << std::endl;
    };
    return newton;
  }

  fem::AdaptiveStepSettings steps() const {
    fem::AdaptiveStepSettings a;
    a.initial_dt_s = scene_.initial_step_s;
    a.min_dt_s = scene_.min_step_s;
    a.max_dt_s = scene_.max_step_s;
    return a;
  }

  void resume() {
    const std::optional<Checkpoint>& c = writer_.checkpoint();
    model_.restore(c->time_s, Eigen::Map<const Eigen::VectorXd>(c->reals.at("fem.unknowns").data(),
                                                                 static_cast<Eigen::Index>(c->reals.at("fem.unknowns").size())),
                   c->reals.at("fem.discharged_m2").at(0));
    const std::vector<double>& r = c->reals.at("fem.reference");
    reference_ = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
    dt_s_ = c->reals.at("fem.dt_s").at(0);
    model_.restore_point_history(c->reals.at("fem.point_history"), c->integers.at("fem.failed_points").at(0));
    step_ = c->step;
    out_ << "resumed      at t = " << model_.time_s() / units::day << " d\n";
  }

  void commit() {
    Checkpoint c;
    c.step = step_;
    c.time_s = model_.time_s();
    c.reals["fem.unknowns"].assign(model_.unknowns().data(), model_.unknowns().data() + model_.unknowns().size());
    c.reals["fem.reference"].assign(reference_.data(), reference_.data() + reference_.size());
    c.reals["fem.discharged_m2"] = {model_.fines().discharged_m2};
    c.reals["fem.dt_s"] = {dt_s_};
    c.reals["fem.point_history"] = model_.point_history();
    c.integers["fem.failed_points"] = {model_.failed_points()};
    writer_.commit(std::move(c));
    steps_since_commit_ = 0;
    model_.forget_factorisation();  // a run resumed from here starts with a fresh one
  }

  double fines_content(int node) const {
    const NodeSite& site = sites_[static_cast<std::size_t>(node)];
    return model_.point_fields(site.element, site.xi).fines_content;
  }
  double mean_fines_content(const std::vector<SoilPoint>& soil) const {
    double sum = 0.0, area = 0.0;
    for (const SoilPoint& p : soil) {
      sum += p.area_m2 * model_.point_fields(p.element, p.xi).fines_content;
      area += p.area_m2;
    }
    return sum / area;
  }
  double settlement_m(int node) const {
    const int dof = model_.dofs().displacement(node, 1);
    return -(model_.unknowns()[dof] - reference_[dof]);
  }

  void append_row(double dt, const fem::ErosionStepReport& report, double step_wall_s) {
    ++step_;
    std::vector<double> row;
    for (std::size_t k = 0; k < watched_.size(); ++k) {
      row.push_back(mean_fines_content(watched_soil_[k]));
      row.push_back(settlement_m(watched_[k]));
    }
    const fem::FinesBudget b = model_.fines();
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
    const fem::Mesh& mesh = model_.mesh();
    const std::size_t nodes = mesh.node_count();
    const std::vector<bool> corner = mesh.corner_nodes();
    std::vector<double> displacement(2 * nodes), pressure(nodes), porosity(nodes), concentration(nodes),
        fines(nodes), flux_x(nodes), flux_y(nodes), shear(nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      const int node = static_cast<int>(n);
      for (int c = 0; c < 2; ++c) {
        const int dof = model_.dofs().displacement(node, c);
        displacement[2 * n + static_cast<std::size_t>(c)] = model_.unknowns()[dof] - reference_[dof];
      }
      if (!corner[n]) continue;
      pressure[n] = model_.value(node, fem::pore_pressure);
      porosity[n] = model_.value(node, fem::porosity);
      concentration[n] = model_.value(node, fem::concentration);
      flux_x[n] = model_.value(node, fem::flux_x);
      flux_y[n] = model_.value(node, fem::flux_y);
      fines[n] = fines_content(node);
    }
    std::vector<double> suffusion_shear(nodes), plastic_shear(nodes), strength(nodes);
    const CriticalStateParams soil = thesis_table_7_1_critical_state();
    for (std::size_t n = 0; n < nodes; ++n) {
      if (!corner[n]) continue;
      const NodeSite& site = sites_[n];
      const int g = fem::nearest_gauss_point(3, site.xi);
      shear[n] = model_.shear_strain(site.element, site.xi, reference_);
      suffusion_shear[n] = model_.suffusion_shear_strain(site.element, g);
      plastic_shear[n] = model_.plastic_shear_strain(site.element, g);
      const fem::PointStressState stress = model_.effective_stress(site.element, g);
      const fem::ErosionPointFields f = model_.point_fields(site.element, fem::gauss_square(3)[static_cast<std::size_t>(g)].xi);
      strength[n] = mobilised_strength(soil, fem::compression_tensor(stress.in_plane_Pa, stress.out_of_plane_Pa),
                                       f.porosity / (1.0 - f.porosity), f.fines_content,
                                       model_.material().minimum_mean_stress_Pa);
    }
    auto mid = [&](std::vector<double> v) { return fem::complete_at_mid_side_nodes(mesh, std::move(v)); };
    flux_x = mid(std::move(flux_x));
    flux_y = mid(std::move(flux_y));
    std::vector<double> flux(2 * nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      flux[2 * n] = flux_x[n];
      flux[2 * n + 1] = flux_y[n];
    }
    fem::XdmfWriter writer(path, mesh);
    writer.write(model_.time_s(), {{"displacement", 2, displacement},
                                   {"pore_pressure", 1, mid(pressure)},
                                   {"porosity", 1, mid(porosity)},
                                   {"fines_content", 1, mid(fines)},
                                   {"concentration", 1, mid(concentration)},
                                   {"flux", 2, flux},
                                   {"shear_strain", 1, mid(shear)},
                                   {"suffusion_shear_strain", 1, mid(suffusion_shear)},
                                   {"plastic_shear_strain", 1, mid(plastic_shear)},
                                   {"mobilised_strength", 1, mid(strength)}});
    return {fines, plastic_shear};
  }

  // Localisation along the paths of thesis Fig 7.6: the mean plastic shear strain of the corner
  // nodes within 1 m of the straight path from the seepage point to the slope crest (toe), over
  // its mean in the eroded zone. Above 1 the strain concentrates along the path, as a band does.
  void summarise_shear_paths(int day, const std::vector<double>& shear, const std::vector<double>& fines) {
    const Eigen::Vector2d& seepage = model_.mesh().nodes_m[static_cast<std::size_t>(watched_[2])];
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector2d path = model_.mesh().nodes_m[static_cast<std::size_t>(watched_[k])] - seepage;
      const double ratio = ratio_to_eroded_zone(shear, fines, [&](const Eigen::Vector2d& x) {
        const double along = std::clamp((x - seepage).dot(path) / path.squaredNorm(), 0.0, 1.0);
        return (x - seepage - along * path).norm() <= 1.0;
      });
      writer_.write_summary(std::string("shear_path_ratio_") + watched_keys[k] + "_day" + std::to_string(day), ratio, "-",
                            "mean plastic shear strain within 1 m of the path from the seepage point to the node, over its mean in the eroded zone");
    }
  }

  // The mean of a corner-node field over the nodes `near` accepts, over its mean in the eroded
  // zone; 0 when either set is empty or the zone's mean is not positive.
  double ratio_to_eroded_zone(const std::vector<double>& field, const std::vector<double>& fines,
                              const std::function<bool(const Eigen::Vector2d&)>& near) const {
    const fem::Mesh& mesh = model_.mesh();
    const std::vector<bool> corner = mesh.corner_nodes();
    const double threshold = eroded_level();
    double zone_sum = 0.0, zone_count = 0.0, near_sum = 0.0, near_count = 0.0;
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (!corner[n]) continue;
      if (fines[n] < threshold) {
        zone_sum += field[n];
        ++zone_count;
      }
      if (near(mesh.nodes_m[n])) {
        near_sum += field[n];
        ++near_count;
      }
    }
    const double zone_mean = zone_count > 0.0 ? zone_sum / zone_count : 0.0;
    return zone_mean > 0.0 && near_count > 0.0 ? near_sum / near_count / zone_mean : 0.0;
  }

  // Where the plastic shear strain grew since the last output day: its mean within 2.5 m of the
  // slope toe and of the slope crest over its mean in the eroded zone (corner nodes). Above 1 the
  // growth concentrates there. Not written for the first output day of a process (a resumed run
  // starts without the last day's field).
  void summarise_shear_growth(int day, const std::vector<double>& shear, const std::vector<double>& fines) {
    std::vector<double> growth(shear.size());
    for (std::size_t n = 0; n < shear.size(); ++n) growth[n] = shear[n] - last_plastic_shear_[n];
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector2d& site = model_.mesh().nodes_m[static_cast<std::size_t>(watched_[k])];
      const double ratio = ratio_to_eroded_zone(growth, fines, [&](const Eigen::Vector2d& x) { return (x - site).norm() <= 2.5; });
      writer_.write_summary(std::string("shear_growth_ratio_") + watched_keys[k] + "_day" + std::to_string(day), ratio, "-",
                            "mean plastic shear-strain growth since the last output day within 2.5 m of the node, over its mean in the eroded zone");
    }
  }

  // f_c0 - (f_c0 - f_rhs)/4: below it a node counts as eroded.
  double eroded_level() const {
    return scene_.initial_fines_content - 0.25 * (scene_.initial_fines_content - scene_.residual_fines_content);
  }

  // The eroded zone at an output day: corner nodes whose f_c fell by more than a quarter of
  // what can erode (f_c0 - f_rhs); its share of the corner nodes and its reach, the largest
  // distance of such a node from the seepage point.
  void summarise_eroded_zone(int day, const std::vector<double>& fines) {
    const fem::Mesh& mesh = model_.mesh();
    const std::vector<bool> corner = mesh.corner_nodes();
    const double threshold = eroded_level();
    const Eigen::Vector2d seepage = mesh.nodes_m[static_cast<std::size_t>(watched_[2])];
    double eroded = 0.0, corners = 0.0, reach = 0.0;
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (!corner[n]) continue;
      ++corners;
      if (fines[n] < threshold) {
        ++eroded;
        reach = std::max(reach, (mesh.nodes_m[n] - seepage).norm());
      }
    }
    const std::string d = "_day" + std::to_string(day);
    writer_.write_summary("eroded_node_share" + d, eroded / corners, "-",
                          "corner nodes with f_c below f_c0 - (f_c0 - f_rhs)/4, over all corner nodes");
    writer_.write_summary("eroded_zone_reach" + d, reach, "m",
                          "largest distance of such a node from the seepage point");
  }

  std::filesystem::path fields_path(int day) const {
    std::filesystem::path p = file_;
    return p.replace_filename(p.stem().string() + "-day" + std::to_string(day) + ".xdmf");
  }

  void write_summary(double wall_s) {
    const fem::FinesBudget b = model_.fines();
    for (std::size_t k = 0; k < std::size(watched_keys); ++k) {
      const Eigen::Vector2d& x = model_.mesh().nodes_m[static_cast<std::size_t>(watched_[k])];
      const Eigen::Vector2d& seepage = model_.mesh().nodes_m[static_cast<std::size_t>(watched_[2])];
      writer_.write_summary(std::string("distance_to_seepage_point_") + watched_keys[k], (x - seepage).norm(), "m",
                            "distance of the watched node from the seepage point");
    }
    // Does the displacement lag the fines loss? The days to 90 % of each's change at the end.
    const std::vector<double>& t = writer_.values("t");
    for (const char* key : {"slope_crest", "slope_toe"}) {
      const std::string node(key);
      writer_.write_summary("t90_fines_loss_" + node, time_to_fraction(t, writer_.values("fines_content_" + node), 0.9) / units::day,
                            "d", "time to 90 % of the final fines loss at the node");
      writer_.write_summary("t90_settlement_" + node, time_to_fraction(t, writer_.values("settlement_" + node), 0.9) / units::day,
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

  void draw_charts() {
    const std::vector<double>& t = writer_.values("t");
    std::vector<double> days(t.size());
    std::transform(t.begin(), t.end(), days.begin(), [](double s) { return s / units::day; });
    std::filesystem::path base = file_;
    base.replace_extension();
    Chart fines{scene_.name + ": fines content at the watched nodes", "time [d]", "f_c [-]", false, false, {}, "top right"};
    Chart settlement{scene_.name + ": settlement at the watched nodes", "time [d]", "settlement [mm]", false, false, {}, "top left"};
    for (std::size_t k = 0; k < std::size(watched_points); ++k) {
      fines.series.push_back({watched_points[k], days, writer_.values(std::string("fines_content_") + watched_keys[k])});
      std::vector<double> mm = writer_.values(std::string("settlement_") + watched_keys[k]);
      for (double& v : mm) v *= 1e3;
      settlement.series.push_back({watched_points[k], days, mm});
    }
    draw_png(fines, base.string() + "-fines.png");
    draw_png(settlement, base.string() + "-settlement.png");
    if (last_fines_.empty()) return;
    const std::string day = std::to_string(static_cast<int>(std::lround(t.back() / units::day)));
    draw_corner_map("fines content at day " + day, "f_c", last_fines_, base.string() + "-fines-map.png");
    draw_corner_map("plastic shear strain at day " + day, "eps_d^p", last_plastic_shear_,
                    base.string() + "-shear-map.png");
    out_ << "charts       " << base.string() << "-{fines,settlement,fines-map,shear-map}.png\n";
  }

  // A field of the last output day at the corner nodes.
  void draw_corner_map(const std::string& title, const std::string& label, const std::vector<double>& field,
                       const std::string& png_path) const {
    const fem::Mesh& mesh = model_.mesh();
    const std::vector<bool> corner = mesh.corner_nodes();
    FieldMap map{scene_.name + ": " + title, "x [m]", "y [m]", label, {}, {}, {}};
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (!corner[n]) continue;
      map.x.push_back(mesh.nodes_m[n].x());
      map.y.push_back(mesh.nodes_m[n].y());
      map.value.push_back(field[n]);
    }
    draw_field_png(map, png_path);
  }

  FemScene scene_;
  FemRunOptions options_;
  std::ostream& out_;
  std::string file_;
  ErosionModel model_;
  std::vector<NodeSite> sites_;
  RunWriter writer_;
  std::vector<int> watched_;
  std::vector<std::vector<SoilPoint>> watched_soil_;  // per watched node, the soil its f_c averages
  Eigen::VectorXd reference_;  // the unknowns after the undrained start
  std::vector<double> last_fines_, last_plastic_shear_;  // of the last output day
  std::chrono::steady_clock::time_point step_start_, last_iteration_note_;
  double dt_s_ = 0.0;
  std::int64_t step_ = 0;
  std::int64_t steps_since_commit_ = 0;
};

}  // namespace

FemScene load_fem_scene(const std::string& file) { return make_fem_scene(load_kind(file, "fem")); }

void run_fem_scene(const FemScene& scene, const FemRunOptions& options, std::ostream& out) {
  FemRun(scene, options, out).run();
}

}  // namespace suffusion::cli
