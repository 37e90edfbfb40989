#include "suffusion/training/sweep_cases.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "print_to.hpp"
#include "suffusion/common/atomic_file.hpp"
#include "suffusion/common/bad_input.hpp"
#include "suffusion/common/run_file.hpp"
#include "suffusion/training/scene_kinds.hpp"

namespace suffusion::training {

namespace {

namespace fs = std::filesystem;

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

bool run_complete(const fs::path& run_file) {
  if (!fs::exists(run_file)) return false;
  try {
    return RunReader(run_file).integer_attribute("complete") == 1;
  } catch (const std::exception&) {
    return false;  // damaged: rerun
  }
}

void read_summary(SweepCase& c) {
  const RunReader run(c.run_file);
  c.wall_s = run.real_attribute("wall_seconds");  // the run's own, resumed parts included
  for (const SummaryValue& v : run.summary()) {
    if (v.name == "final_mass_loss_ratio") c.mass_loss = v.value;
    if (v.name == "critical_gradient") c.critical = v.value;
  }
}

}  // namespace

bool keep_if_complete(SweepCase& c) {
  if (!run_complete(c.run_file)) return false;
  c.status = "complete";
  c.exit_code = 0;
  read_summary(c);
  return true;
}

std::vector<std::string> sweep_scene_files(const SweepFile& sweep) { return matching_files(sweep.scenes); }

std::vector<SweepCase> sweep_cases(const SweepFile& sweep) {
  const std::vector<std::string> scenes = sweep_scene_files(sweep);
  std::vector<SweepCase> cases;
  for (std::int64_t seed = 1; seed <= sweep.seeds; ++seed) {
    for (const std::string& scene : scenes) {
      SweepCase c;
      c.scene_file = scene;
      c.kind = config::load_scene(scene, scene_kinds()).schema().kind;
      if (c.kind != "dem" && c.kind != "fem") {
        throw BadInput("train sweep: " + scene + " is a '" + c.kind + "' scene; accepted: dem and fem scenes");
      }
      if (c.kind == "fem" && seed > 1) continue;  // deterministic: one run a scene
      c.seed = seed;
      const std::string stem = fs::path(scene).stem().string();
      c.run_file = fs::path(sweep.out_dir) /
                   (c.kind == "fem" ? stem + ".h5"
                                    : stem + "-fidelity" + std::to_string(sweep.fidelity) + "-seed" + std::to_string(seed) + ".h5");
      keep_if_complete(c);
      cases.push_back(c);
    }
  }
  return cases;
}

// Starts `suffusion -q dem` (or `fem`) on the case, its output in RUN.log; resumes a partial run file.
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
  std::vector<std::string> args{"suffusion", "-q", c.kind, c.scene_file, "--out", c.run_file.string()};
  if (c.kind == "dem") {
    for (const std::string& a : {std::string("--fidelity"), std::to_string(fidelity), std::string("--seed"), std::to_string(c.seed)}) {
      args.push_back(a);
    }
  }
  args.insert(args.end(), c.dem_arguments.begin(), c.dem_arguments.end());
  if (resume) args.push_back("--resume");
  const std::string log = c.run_file.string() + ".log";
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The run ends with the sweep that started it (killed or interrupted), so that no orphan
    // goes on writing a run file that a resumed sweep starts again.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(128 + SIGTERM);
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

void finish(SweepCase& c, int wait_status, double wall_s, std::ostream& log) {
  c.wall_s = wall_s;
  c.exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  if (c.exit_code == 0 && run_complete(c.run_file)) {
    c.status = "complete";
    read_summary(c);
    return;
  }
  c.status = "failed";
  log << "train sweep: " << c.scene_file << " seed " << c.seed << " failed (exit " << c.exit_code << "), see "
      << c.run_file.string() << ".log\n";
}

fs::path catalogue_path(const SweepFile& sweep) { return fs::path(sweep.out_dir) / (sweep.name + ".csv"); }

void write_catalogue(const SweepFile& sweep, const std::vector<SweepCase>& cases) {
  const fs::path file = catalogue_path(sweep);
  std::ostringstream csv;
  csv.precision(17);
  csv << "scene_file,seed,fidelity,run_file,status,worker,exit_code,wall_s,final_mass_loss_ratio,critical_gradient\n";
  for (const SweepCase& c : cases) {
    csv << c.scene_file << ',' << c.seed << ',' << sweep.fidelity << ',' << c.run_file.string() << ',' << c.status << ','
        << c.worker << ',' << c.exit_code << ',' << c.wall_s << ',' << c.mass_loss << ',' << c.critical << '\n';
  }
  replace_atomically(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << csv.str();
    if (!out.flush()) throw std::runtime_error("train sweep: cannot write " + temporary.string());
  });
}

std::size_t count(const std::vector<SweepCase>& cases, const char* status) {
  std::size_t n = 0;
  for (const SweepCase& c : cases) n += c.status == status ? 1 : 0;
  return n;
}

std::size_t run_in_pool(const SweepFile& sweep, std::vector<SweepCase>& cases, std::int64_t processes,
                        std::ostream& progress) {
  progress << "sweep " << sweep.name << ": " << cases.size() << " cases, " << count(cases, "complete")
            << " complete already, " << processes << " at a time\n";
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0, done = 0;
  double finished_wall = 0.0;
  while (true) {
    while (static_cast<std::int64_t>(running.size()) < processes && next < cases.size()) {
      SweepCase& c = cases[next];
      if (c.status == "pending") {
        running[launch(c, sweep.fidelity)] = {next, Clock::now()};
        c.status = "running";
        c.worker = "pool";
      }
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    SweepCase& c = cases[it->second.first];
    finish(c, status, std::chrono::duration<double>(Clock::now() - it->second.second).count(), progress);
    running.erase(it);
    if (c.status == "complete") {
      ++done;
      finished_wall += c.wall_s;
    }
    write_catalogue(sweep, cases);
    const std::size_t left = count(cases, "pending");
    const double eta = done > 0 ? finished_wall / static_cast<double>(done) *
                                      std::ceil(static_cast<double>(left + running.size()) / static_cast<double>(processes))
                                : NAN;
    print_to(progress, "sweep %s: %zu done, %zu running, %zu failed, %zu to start; ETA %.0f s\n",
             sweep.name.c_str(), count(cases, "complete"), running.size(), count(cases, "failed"), left, eta);
  }
  write_catalogue(sweep, cases);
  return count(cases, "failed");
}

}  // namespace suffusion::training
