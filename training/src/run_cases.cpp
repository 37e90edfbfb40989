#include "suffusion/training/run_cases.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>


namespace suffusion::training {

namespace {

constexpr const char* erosion_runs_needed = "the erosion fit needs dem_ref suffusion runs";

ErosionCase erosion_case(const RunReader& run, double peak_stress_ratio) {
  const std::string name = run.path().string();
  const std::vector<double> time = run.series("t").values;
  const std::vector<double> loss = run.series("mass_loss_ratio").values,
                            velocity = run.series("superficial_velocity").values,
                            gradient = run.series("hydraulic_gradient").values,
                            p = run.series("mean_stress").values, q = run.series("deviatoric_stress").values;
  ErosionCase c;
  c.name = run.text_attribute("scene");
  double v_sum = 0.0, p_sum = 0.0, q_sum = 0.0, lowest = INFINITY, highest = -INFINITY, start = NAN;
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (std::isnan(gradient[r])) continue;  // the gradient is NaN outside the suffusion test
    if (std::isnan(start)) start = time[r];
    c.time_s.push_back(time[r] - start);
    c.mass_loss.push_back(loss[r]);
    v_sum += velocity[r];
    p_sum += p[r];
    q_sum += q[r];
    lowest = std::min(lowest, gradient[r]);
    highest = std::max(highest, gradient[r]);
  }
  if (c.time_s.size() < 3) throw std::invalid_argument("train: " + name + " holds no suffusion test (fewer than 3 rows)");
  if (highest - lowest > 1e-9 * highest) {
    throw std::invalid_argument("train: " + name + ": the gradient runs from " + std::to_string(lowest) + " to " +
                                std::to_string(highest) +
                                "; the erosion law's fit needs runs at a constant gradient (erosion.schedule = \"constant\")");
  }
  const double rows = static_cast<double>(c.time_s.size());
  // The upward seepage force loads the top wall and unloads the bottom one, so the walls of an
  // isotropic sample read a slightly negative q: eta is taken as at least 0 (the law's domain).
  c.conditions = {v_sum / rows, p_sum / rows, std::max(0.0, q_sum / p_sum), peak_stress_ratio};
  return c;
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

}  // namespace

std::unique_ptr<RunReader> open_dem_run(const std::filesystem::path& file, const std::string& needed) {
  std::unique_ptr<RunReader> run;
  try {
    run = std::make_unique<RunReader>(file);
  } catch (const std::exception& error) {
    throw std::invalid_argument("train: " + file.string() + ": " + error.what());
  }
  if (run->text_attribute("solver") != "dem_ref") {
    throw std::invalid_argument("train: " + file.string() + " is a run file of " + run->text_attribute("solver") + "; " +
                                needed);
  }
  return run;
}

double summary_value(const RunReader& run, const std::string& name) {
  for (const SummaryValue& v : run.summary()) {
    if (v.name == name) return v.value;
  }
  return NAN;
}

ErosionCase erosion_case_from_run(const std::filesystem::path& file, double peak_stress_ratio) {
  return erosion_case(*open_dem_run(file, erosion_runs_needed), peak_stress_ratio);
}

RunCase run_case_from_file(const std::filesystem::path& file, double peak_stress_ratio) {
  const std::unique_ptr<RunReader> run = open_dem_run(file, erosion_runs_needed);
  RunCase r;
  r.erosion = erosion_case(*run, peak_stress_ratio);
  r.file = file;
  if (!run->complete()) throw std::invalid_argument("train: " + file.string() + " is an incomplete (interrupted) run");
  r.schema_version = run->integer_attribute("schema_version");
  r.solver_version = run->text_attribute("solver_version");
  r.seed = run->integer_attribute("seed");
  r.wall_s = run->real_attribute("wall_seconds");
  const double fidelity = summary_value(*run, "fidelity");
  r.fidelity = std::isfinite(fidelity) ? static_cast<std::int64_t>(fidelity) : 1;
  return r;
}

void check_runs_fit_together(const std::vector<RunCase>& runs) {
  if (runs.empty()) throw std::invalid_argument("train: no run files to fit");
  const RunCase& first = runs.front();
  for (const RunCase& r : runs) {
    const auto mixed = [&](const std::string& what, const std::string& a, const std::string& b) {
      throw std::invalid_argument("train: runs of different " + what + " cannot be fitted together: " +
                                  first.file.string() + " has " + a + ", " + r.file.string() + " has " + b +
                                  "; fit the runs of one " + what + " at a time");
    };
    if (r.schema_version != first.schema_version) {
      mixed("run-file schema versions", std::to_string(first.schema_version), std::to_string(r.schema_version));
    }
    if (r.solver_version != first.solver_version) mixed("solver versions", first.solver_version, r.solver_version);
    if (r.fidelity != first.fidelity) mixed("fidelities", std::to_string(first.fidelity), std::to_string(r.fidelity));
  }
}

std::vector<std::filesystem::path> catalogue_run_files(const std::filesystem::path& catalogue) {
  std::ifstream in(catalogue);
  if (!in) throw std::invalid_argument("train: cannot read the catalogue " + catalogue.string());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw std::invalid_argument("train: " + catalogue.string() + " is not a sweep catalogue (no column '" + name +
                                  "'; `suffusion train sweep` writes them)");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t file_column = column("run_file"), status_column = column("status");
  std::vector<std::filesystem::path> files;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    if (fields.size() == header.size() && fields[status_column] == "complete") files.emplace_back(fields[file_column]);
  }
  if (files.empty()) throw std::invalid_argument("train: the catalogue " + catalogue.string() + " lists no complete run");
  return files;
}

std::vector<std::filesystem::path> run_files_of(const std::vector<std::string>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const std::string& input : inputs) {
    if (std::filesystem::path(input).extension() != ".csv") {
      files.emplace_back(input);
      continue;
    }
    for (const std::filesystem::path& file : catalogue_run_files(input)) {
      const std::filesystem::path beside = std::filesystem::path(input).parent_path() / file.filename();
      const bool moved = !std::filesystem::exists(file) && std::filesystem::exists(beside);
      files.push_back(moved ? beside : file);
    }
  }
  return files;
}

std::vector<RunCase> runs_of(const std::vector<std::string>& inputs, double peak_stress_ratio) {
  std::vector<RunCase> runs;
  for (const std::filesystem::path& file : run_files_of(inputs)) runs.push_back(run_case_from_file(file, peak_stress_ratio));
  check_runs_fit_together(runs);
  return runs;
}

}  // namespace suffusion::training
