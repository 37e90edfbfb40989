#include "suffusion/training/report_thesis.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "print_to.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/thesis_cases.hpp"
#include "suffusion/training/chart.hpp"

namespace suffusion::training {

namespace {

// The eleven CFD-DEM cases of thesis Table 6.2 as element runs: final mass loss per case (CSV,
// Markdown table on `out`) and m_e(t) of each (PNG).
void report_thesis_cases(const std::string& out_dir, std::ostream& out) {
  std::filesystem::create_directories(out_dir);
  const std::string base = out_dir + "/thesis-table6-2";
  std::ofstream csv(base + ".csv");
  if (!csv) throw BadInput("report: cannot write " + base + ".csv");
  csv << "case,gradient,mean_stress_kPa,stress_ratio,void_ratio,duration_s,final_mass_loss_percent,"
         "final_permeability_ratio,final_axial_strain_percent\n";
  out << "| case | i | p' [kPa] | eta | m_e at end [%] | k/k0 at end | eps_a at end [%] |\n"
      << "|---|---|---|---|---|---|---|\n";
  Chart chart{"Thesis Table 6.2 cases: element model (Table 6.3 erosion law)", "time [s]",
              "mass loss ratio [%]", false, false, {}};
  for (const ThesisCase& c : thesis_table_6_2_cases) {
    const ElementParams params = thesis_case_params(c);
    const ElementSeries s = integrate_cvode(ElementModel(params), GradientSchedule::constant(c.gradient),
                                            {c.duration_s, 0.1}, 1e-8, 1e-12);
    const ElementResponse& end = s.rows.back();
    print_to(out, "| %d | %g | %g | %g | %.2f | %.3f | %.4f |\n", c.number, c.gradient, c.mean_stress_Pa / 1e3,
             c.stress_ratio, 100 * end.mass_loss, end.permeability_m_s / params.permeability.initial_m_s,
             100 * end.axial_strain);
    csv << c.number << ',' << c.gradient << ',' << c.mean_stress_Pa / 1e3 << ',' << c.stress_ratio << ','
        << c.void_ratio << ',' << c.duration_s << ',' << 100 * end.mass_loss << ','
        << end.permeability_m_s / params.permeability.initial_m_s << ',' << 100 * end.axial_strain << '\n';
    char name[256];
    std::snprintf(name, sizeof name, "%d: i = %g, p' = %g kPa, eta = %g", c.number, c.gradient,
                  c.mean_stress_Pa / 1e3, c.stress_ratio);
    ChartSeries curve{name, {}, {}};
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      curve.x.push_back(s.time_s[k]);
      curve.y.push_back(100 * s.rows[k].mass_loss);
    }
    chart.series.push_back(curve);
  }
  draw_png(chart, base + ".png");
  out << "wrote " << base << ".csv and " << base << ".png\n";
}

// The laboratory tests GS-C-1, 5, 6 of thesis §6.4 (Table 6.4 parameters, the Chang & Zhang
// schedule, RK4 at 1-min steps): the series (CSV), a Markdown table every hour on `out`, and
// mass loss, permeability ratio and axial strain against time (three PNGs, after Fig 6.14).
void report_thesis_laboratory(const std::string& out_dir, std::ostream& out) {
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
  out << "| test | q [kPa] | m_e at 60 / 120 / 180 / 240 / 300 min [%] | k/k(0) at end | eps_a at end [%] | end |\n"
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
    out << "| " << t.name << " | " << t.deviatoric_Pa / 1e3 << " | " << hourly << " | "
        << format_fixed(end.permeability_m_s / k0, 2) << " | " << format_fixed(100 * end.axial_strain, 3) << " | "
        << how << " |\n";
    mass.series.push_back(m);
    conductivity.series.push_back(k);
    strain.series.push_back(e);
  }
  draw_png(mass, base + "-mass-loss.png");
  draw_png(conductivity, base + "-permeability.png");
  draw_png(strain, base + "-axial-strain.png");
  out << "wrote " << base << ".csv and " << base << "-{mass-loss,permeability,axial-strain}.png\n";
}

}  // namespace

void report_thesis(const std::string& out_dir, std::ostream& out) {
  report_thesis_cases(out_dir, out);
  report_thesis_laboratory(out_dir, out);
}

}  // namespace suffusion::training
