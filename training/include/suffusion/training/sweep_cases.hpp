// The cases of a sweep (sweep_file.hpp) and what runs one: each case is a
// `suffusion -q dem` process on one scene and seed, its output in RUN.log, resuming a partial run
// file from its checkpoint; the catalogue OUT_DIR/NAME.csv lists every case with its inputs,
// status, worker, wall time and summary. Shared by the process pool and the MPI ranks.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "suffusion/training/sweep_file.hpp"

namespace suffusion::training {

struct SweepCase {
  std::string scene_file;
  std::string kind = "dem";  // the scene's: dem (seeds and a fidelity) or fem (one run)
  std::int64_t seed = 1;
  std::filesystem::path run_file;
  std::vector<std::string> dem_arguments;  // passed on to `suffusion dem` after the case's own
  std::string status = "pending";  // pending, running, complete, failed
  std::string worker = "kept";     // what ran it: "pool", "rank R of N"; "kept": complete before
  int exit_code = -1;
  double wall_s = 0.0;             // complete: the run file's own (resumed parts included)
  double mass_loss = std::numeric_limits<double>::quiet_NaN(), critical = std::numeric_limits<double>::quiet_NaN();
};

// Marks the case complete, with its summary, when its run file records a complete run; false
// when it does not or cannot be read.
bool keep_if_complete(SweepCase& c);

// Every scene the sweep's pattern names, for every seed (seed outermost: a sweep stopped early
// leaves whole seeds of the design); complete run files are marked complete with their summary.
// Throws BadInput when the pattern names no scene.
std::vector<SweepCase> sweep_cases(const SweepFile& sweep);
// The scene files the sweep's pattern names, sorted; BadInput when none.
std::vector<std::string> sweep_scene_files(const SweepFile& sweep);

// Starts the case's process, this program (`suffusion`) run again; the caller waits for it and
// hands its exit status to finish(). The process gets SIGTERM when its caller dies.
pid_t launch(const SweepCase& c, std::int64_t fidelity);
// Marks the case complete (exit 0 and a complete run file, summary read) or failed (named on
// `log` with its log file).
void finish(SweepCase& c, int wait_status, double wall_s, std::ostream& log);

// The cases still pending, `processes` at a time; rewrites the catalogue as each ends, with
// progress on `progress` (done, running, failed, ETA). Returns how many failed.
std::size_t run_in_pool(const SweepFile& sweep, std::vector<SweepCase>& cases, std::int64_t processes,
                        std::ostream& progress);
std::size_t count(const std::vector<SweepCase>& cases, const char* status);

std::filesystem::path catalogue_path(const SweepFile& sweep);
void write_catalogue(const SweepFile& sweep, const std::vector<SweepCase>& cases);

}  // namespace suffusion::training
