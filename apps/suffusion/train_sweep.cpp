// `suffusion train sweep SWEEP.toml [--processes N]`: the reference runs of a sweep file
// (common/sweep_file.hpp) as parallel `suffusion dem` processes, one core each. A complete run
// file is kept; an incomplete one resumes from its checkpoint (or restarts when it has none);
// each run's output goes to RUN.log. The catalogue OUT_DIR/NAME.csv lists every case with its
// inputs, status, wall time and summary, rewritten as each case ends. Progress on stderr: cases
// done, running, failed, and the ETA. Exit 0 when every case is complete, 1 otherwise.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "suffusion/common/atomic_file.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/common/sweep_file.hpp"

namespace suffusion::cli {

namespace {

namespace fs = std::filesystem;

struct SweepCase {
  std::string scene_file;
  std::int64_t seed = 1;
  fs::path run_file;
  std::string status = "pending";  // pending, running, complete, failed
  int exit_code = -1;
  double wall_s = 0.0;
  double mass_loss = NAN, critical = NAN;
};

// The files `pattern` names: its file name may hold one '*'.
std::vector<std::string> matching_files(const std::string& pattern) {
  const fs::path path(pattern);
  const std::string name = path.filename().string();
  const std::size_t star = name.find('*');
  if (star == std::string::npos) {
    if (!fs::exists(path)) throw BadInput("train sweep: no scene file " + pattern);
    return {pattern};
  }
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw BadInput("train sweep: no folder " + dir.string() + " for scenes = " + pattern);
  const std::string prefix = name.substr(0, star), suffix = name.substr(star + 1);
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string n = entry.path().filename().string();
    if (entry.is_regular_file() && n.size() >= prefix.size() + suffix.size() && n.rfind(prefix, 0) == 0 &&
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) {
      files.push_back(entry.path().string());
    }
  }
  if (files.empty()) throw BadInput("train sweep: no file matches scenes = " + pattern);
  std::sort(files.begin(), files.end());
  return files;
}

bool complete(const fs::path& run_file) {
  if (!fs::exists(run_file)) return false;
  try {
    return RunReader(run_file).integer_attribute("complete") == 1;
  } catch (const std::exception&) {
    return false;  // damaged: rerun
  }
}

void read_summary(SweepCase& c) {
  for (const SummaryValue& v : RunReader(c.run_file).summary()) {
    if (v.name == "final_mass_loss_ratio") c.mass_loss = v.value;
    if (v.name == "critical_gradient") c.critical = v.value;
  }
}

// Starts `suffusion -q dem` on the case, its output in RUN.log; resumes a partial run file.
pid_t launch(const SweepCase& c, std::int64_t fidelity) {
  bool resume = false;
  if (fs::exists(c.run_file)) {
    try {
      resume = RunReader(c.run_file).checkpoint().has_value();
    } catch (const std::exception&) {
      resume = false;
    }
    if (!resume) fs::remove(c.run_file);
  }
  std::vector<std::string> args{"suffusion", "-q", "dem", c.scene_file, "--fidelity", std::to_string(fidelity),
                                "--seed", std::to_string(c.seed), "--out", c.run_file.string()};
  if (resume) args.push_back("--resume");
  const std::string log = c.run_file.string() + ".log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  if (pid < 0) throw std::runtime_error("train sweep: cannot start a process");
  return pid;
}

void write_catalogue(const fs::path& file, const SweepFile& sweep, const std::vector<SweepCase>& cases) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "scene_file,seed,fidelity,run_file,status,exit_code,wall_s,final_mass_loss_ratio,critical_gradient\n";
  for (const SweepCase& c : cases) {
    csv << c.scene_file << ',' << c.seed << ',' << sweep.fidelity << ',' << c.run_file.string() << ',' << c.status << ','
        << c.exit_code << ',' << c.wall_s << ',' << c.mass_loss << ',' << c.critical << '\n';
  }
  replace_atomically(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << csv.str();
    if (!out.flush()) throw std::runtime_error("train sweep: cannot write " + temporary.string());
  });
}

int train_sweep(const std::string& file, std::int64_t processes_option) {
  const SweepFile sweep = make_sweep(load_kind(file, "sweep"));
  const std::int64_t processes = processes_option > 0 ? processes_option : sweep.processes;
  fs::create_directories(sweep.out_dir);
  std::vector<SweepCase> cases;
  // Seed outermost: a sweep stopped early leaves whole seeds of the design.
  const std::vector<std::string> scenes = matching_files(sweep.scenes);
  for (std::int64_t seed = 1; seed <= sweep.seeds; ++seed) {
    for (const std::string& scene : scenes) {
      SweepCase c;
      c.scene_file = scene;
      c.seed = seed;
      c.run_file = fs::path(sweep.out_dir) / (fs::path(scene).stem().string() + "-fidelity" +
                                              std::to_string(sweep.fidelity) + "-seed" + std::to_string(seed) + ".h5");
      if (complete(c.run_file)) {
        c.status = "complete";
        c.exit_code = 0;
        read_summary(c);
      }
      cases.push_back(c);
    }
  }
  const fs::path catalogue = fs::path(sweep.out_dir) / (sweep.name + ".csv");
  std::size_t kept = 0;
  for (const SweepCase& c : cases) kept += c.status == "complete" ? 1 : 0;
  std::cerr << "train sweep " << sweep.name << ": " << cases.size() << " cases, " << kept << " complete already, "
            << processes << " at a time\n";
  using clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<std::size_t, clock::time_point>> running;
  std::size_t next = 0, done = 0, failed = 0;
  double finished_wall = 0.0;
  while (true) {
    while (static_cast<std::int64_t>(running.size()) < processes && next < cases.size()) {
      SweepCase& c = cases[next];
      if (c.status == "pending") {
        running[launch(c, sweep.fidelity)] = {next, clock::now()};
        c.status = "running";
      }
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    SweepCase& c = cases[it->second.first];
    c.wall_s = std::chrono::duration<double>(clock::now() - it->second.second).count();
    c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    running.erase(it);
    if (c.exit_code == 0 && complete(c.run_file)) {
      c.status = "complete";
      read_summary(c);
      ++done;
      finished_wall += c.wall_s;
    } else {
      c.status = "failed";
      ++failed;
      std::cerr << "train sweep: " << c.scene_file << " seed " << c.seed << " failed (exit " << c.exit_code << "), see "
                << c.run_file.string() << ".log\n";
    }
    write_catalogue(catalogue, sweep, cases);
    std::size_t left = 0;
    for (const SweepCase& k : cases) left += k.status == "pending" ? 1 : 0;
    const double eta = done > 0 ? finished_wall / static_cast<double>(done) *
                                      std::ceil(static_cast<double>(left + running.size()) / static_cast<double>(processes))
                                : NAN;
    std::fprintf(stderr, "train sweep %s: %zu done, %zu running, %zu failed, %zu to start; ETA %.0f s\n",
                 sweep.name.c_str(), done + kept, running.size(), failed, left, eta);
  }
  write_catalogue(catalogue, sweep, cases);
  std::cout << "catalogue    " << catalogue.string() << " (" << done + kept << " complete, " << failed << " failed)\n";
  return failed == 0 ? exit_ok : exit_run_failed;
}

}  // namespace

void add_train_sweep(CLI::App& train, int& exit_code) {
  auto* sweep = train.add_subcommand("sweep", "run a sweep's reference runs as parallel processes, resuming interrupted ones");
  auto file = std::make_shared<std::string>();
  auto processes = std::make_shared<std::int64_t>(0);
  sweep->add_option("sweep", *file, "sweep file (TOML, kind = \"sweep\")")->required();
  sweep->add_option("--processes", *processes, "runs at a time (overrides the file's processes)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{256}));
  sweep->footer("Example: suffusion train sweep configs/sweeps/table6-2-fidelity4.toml --processes 2");
  sweep->callback([file, processes, &exit_code] { exit_code = train_sweep(*file, *processes); });
}

}  // namespace suffusion::cli
