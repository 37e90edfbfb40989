#include "suffusion/training/dam_runs.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/piecewise_linear.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/predictor/conventions.hpp"

namespace suffusion::training {

namespace fs = std::filesystem;

const std::vector<double>& DamRun::at(const std::string& series_name) const {
  const auto it = series.find(series_name);
  if (it == series.end()) throw BadInput("dam run " + name + ": no series '" + series_name + "' (a fem_ref dam run with the sweep's watched points is needed)");
  return it->second;
}

std::vector<double> resample(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& at) {
  const PiecewiseLinear f{t, y};
  std::vector<double> out(at.size());
  std::transform(at.begin(), at.end(), out.begin(), [&](double x) { return f.at(x); });
  return out;
}

namespace {

bool complete(const fs::path& file) {
  try {
    return fs::exists(file) && RunReader(file).integer_attribute("complete") == 1;
  } catch (const std::exception&) {
    return false;
  }
}

DamRun read_run(const fs::path& file) {
  const RunReader reader(file);
  if (reader.text_attribute("solver") != "fem_ref") throw BadInput(file.string() + ": not a fem_ref run");
  DamRun run;
  run.name = reader.text_attribute("scene");
  run.shape = run.name.substr(run.name.find_last_of('-') + 1);
  run.scene = make_fem_scene(config::parse_scene(reader.text_attribute("scene_toml"), file.string(), {&config::fem_schema()}));
  run.wall_s = reader.real_attribute("wall_seconds");
  const std::vector<double> t = reader.series("t").values;
  for (double day = 0.0; day * units::day <= run.scene.duration_s * (1.0 + 1e-12); day += 1.0) {
    run.t_s.push_back(day * units::day);
  }
  for (const std::string& name : reader.series_names()) {
    if (name != "t") run.series[name] = resample(t, reader.series(name).values, run.t_s);
  }
  return run;
}

}  // namespace

std::vector<DamRunPair> read_dam_runs(const std::string& folder, std::vector<std::string>& skipped) {
  if (!fs::is_directory(folder)) throw BadInput("train fit-dam: no folder " + folder);
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".h5" && n.find("-off.h5") == std::string::npos && n.find("-day") == std::string::npos &&
        n.find("-last") == std::string::npos) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<DamRunPair> pairs;
  for (const fs::path& file : files) {
    fs::path twin = file;
    twin.replace_filename(file.stem().string() + "-off.h5");
    if (!complete(file) || !complete(twin)) {
      skipped.push_back(file.stem().string());
      continue;
    }
    pairs.push_back({read_run(file), read_run(twin)});
  }
  if (pairs.empty()) throw BadInput("train fit-dam: no complete run with its twin NAME-off.h5 in " + folder);
  return pairs;
}

}  // namespace suffusion::training
