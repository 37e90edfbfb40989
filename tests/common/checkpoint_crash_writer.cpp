// Child process of checkpoint_crash_test, killed by it at a random moment: appends 100 rows
// to the run file named in argv[1], commits the deterministic checkpoint of step K, prints
// "committed K", and repeats for K = 0, 1, 2, ...
#include <cstdio>
#include <exception>

#include "deterministic_checkpoint.hpp"
#include "suffusion/common/run_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: checkpoint_crash_writer RUN.h5\n");
    return 2;
  }
  try {
    suffusion::RunWriter writer(argv[1], {"crash-test", "1", "crash", "", 0, 1},
                                {{"square", "-", "row index squared"}});
    for (std::int64_t step = 0;; ++step) {
      for (int k = 0; k < suffusion::testing::rows_per_commit; ++k) {
        const double row = static_cast<double>(writer.rows());
        const double values[] = {row * row};
        writer.append(0.5 * row, values);
      }
      writer.commit(suffusion::testing::deterministic_checkpoint(step));
      std::printf("committed %lld\n", static_cast<long long>(step));
      std::fflush(stdout);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "checkpoint_crash_writer: %s\n", error.what());
    return 1;
  }
}
