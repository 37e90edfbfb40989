// `suffusion train sweep SWEEP.toml [--processes N]`: the reference runs of a sweep file
// (common/sweep_file.hpp), each a `suffusion dem` process (sweep_cases.hpp). On one machine, a
// pool of N processes, one core each; under `mpirun -np N` (a build with MPI), one case at a
// time per rank (sweep_mpi.hpp). A complete run file is kept; an incomplete one resumes from its
// checkpoint (or restarts when it has none). The pool rewrites the catalogue as each case ends;
// progress on stderr: cases done, running, failed, and the ETA. Exit 0 when every case is
// complete, 1 otherwise.
#include <iostream>

#include "commands.hpp"
#include "sweep_cases.hpp"
#include "sweep_mpi.hpp"

namespace suffusion::cli {

namespace {

int train_sweep(const std::string& file, std::int64_t processes_option) {
  const SweepFile sweep = make_sweep(load_kind(file, "sweep"));
  std::filesystem::create_directories(sweep.out_dir);
  std::vector<SweepCase> cases = sweep_cases(sweep);
  int result = exit_ok;
  if (launched_by_mpi()) {
    if (processes_option > 0) throw BadInput("train sweep: --processes is for the process pool; under mpirun, -np sets the ranks");
#ifdef SUFFUSION_HAVE_MPI
    bool root = false;
    result = sweep_on_mpi_ranks(sweep, cases, root);
    if (!root) return result;
#else
    throw BadInput("train sweep: started by mpirun, but this suffusion was built without MPI (SUFFUSION_WITH_MPI, "
                   "libopenmpi-dev); run it without mpirun for the process pool, or rebuild with MPI");
#endif
  } else {
    result = run_in_pool(sweep, cases, processes_option > 0 ? processes_option : sweep.processes);
  }
  std::cout << "catalogue    " << catalogue_path(sweep).string() << " (" << count(cases, "complete") << " complete, "
            << count(cases, "failed") << " failed)\n";
  return result;
}

}  // namespace

void add_train_sweep(CLI::App& train, int& exit_code) {
  auto* sweep = train.add_subcommand("sweep", "run a sweep's reference runs as parallel processes, resuming interrupted ones");
  auto file = std::make_shared<std::string>();
  auto processes = std::make_shared<std::int64_t>(0);
  sweep->add_option("sweep", *file, "sweep file (TOML, kind = \"sweep\")")->required();
  sweep->add_option("--processes", *processes, "runs at a time (overrides the file's processes; not under mpirun)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{256}));
  sweep->footer("Example: suffusion train sweep configs/sweeps/table6-2-fidelity4.toml --processes 2\n"
                "         mpirun -np 8 suffusion train sweep configs/sweeps/table6-2-fidelity4.toml");
  sweep->callback([file, processes, &exit_code] { exit_code = train_sweep(*file, *processes); });
}

}  // namespace suffusion::cli
