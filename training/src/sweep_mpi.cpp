#include "sweep_mpi.hpp"

#include <mpi.h>
#include <sys/wait.h>

#include <chrono>
#include <ostream>
#include <string>

#include "print_to.hpp"

namespace suffusion::training {

namespace {

// What a rank sends rank 0 of each case it ran: status (1 complete, 2 failed), exit code, wall
// time, final mass loss, critical gradient.
constexpr int fields = 5;

std::string worker_name(int rank, int ranks) { return "rank " + std::to_string(rank) + " of " + std::to_string(ranks); }

}  // namespace

bool sweep_on_mpi_ranks(const SweepFile& sweep, std::vector<SweepCase>& cases, bool& root, std::ostream& progress) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  root = rank == 0;
  const std::string worker = worker_name(rank, ranks);
  std::vector<std::size_t> mine;
  std::size_t pending = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (cases[k].status != "pending") continue;
    if (static_cast<int>(pending % static_cast<std::size_t>(ranks)) == rank) mine.push_back(k);
    ++pending;
  }
  if (root) {
    print_to(progress, "train sweep %s: %zu cases, %zu complete already, %d ranks\n", sweep.name.c_str(), cases.size(),
             cases.size() - pending, ranks);
  }
  using Clock = std::chrono::steady_clock;
  std::vector<double> outcome(cases.size() * fields, 0.0);
  double wall_sum = 0.0;
  for (std::size_t n = 0; n < mine.size(); ++n) {
    SweepCase& c = cases[mine[n]];
    const Clock::time_point start = Clock::now();
    const pid_t pid = launch(c, sweep.fidelity);
    int status = 0;
    ::waitpid(pid, &status, 0);
    finish(c, status, std::chrono::duration<double>(Clock::now() - start).count(), progress);
    c.worker = worker;
    wall_sum += c.wall_s;
    double* o = &outcome[mine[n] * fields];
    o[0] = c.status == "complete" ? 1.0 : 2.0;
    o[1] = c.exit_code;
    o[2] = c.wall_s;
    o[3] = c.mass_loss;
    o[4] = c.critical;
    const double eta = wall_sum / static_cast<double>(n + 1) * static_cast<double>(mine.size() - n - 1);
    print_to(progress, "train sweep %s %s: %s seed %lld %s; %zu of %zu done, ETA %.0f s\n", sweep.name.c_str(),
             worker.c_str(), c.scene_file.c_str(), static_cast<long long>(c.seed), c.status.c_str(), n + 1,
             mine.size(), eta);
  }
  std::vector<double> gathered(root ? outcome.size() * static_cast<std::size_t>(ranks) : 0);
  MPI_Gather(outcome.data(), static_cast<int>(outcome.size()), MPI_DOUBLE, gathered.data(),
             static_cast<int>(outcome.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  int complete = 1;  // an int for MPI_Bcast
  if (root) {
    for (int r = 0; r < ranks; ++r) {
      for (std::size_t k = 0; k < cases.size(); ++k) {
        const double* o = &gathered[(static_cast<std::size_t>(r) * cases.size() + k) * fields];
        if (o[0] == 0.0) continue;  // not this rank's case
        SweepCase& c = cases[k];
        c.status = o[0] == 1.0 ? "complete" : "failed";
        c.worker = worker_name(r, ranks);
        c.exit_code = static_cast<int>(o[1]);
        c.wall_s = o[2];
        c.mass_loss = o[3];
        c.critical = o[4];
      }
    }
    write_catalogue(sweep, cases);
    for (const SweepCase& c : cases) complete = c.status == "complete" ? complete : 0;
  }
  MPI_Bcast(&complete, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return complete == 1;
}

}  // namespace suffusion::training
