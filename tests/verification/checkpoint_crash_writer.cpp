// Child process of checkpoint_crash_test, killed by it at a random moment.
//
//   checkpoint_crash_writer checkpoint FILE   commits deterministic checkpoints 0, 1, 2, ...
//                                             to FILE and prints "committed K" after each
//   checkpoint_crash_writer run FILE          appends rows to the run file FILE, committing a
//                                             checkpoint every 100 rows, printing "committed K"
#include <cstdio>
#include <cstring>
#include <exception>

#include "deterministic_checkpoint.hpp"
#include "suffusion/common/checkpoint.hpp"
#include "suffusion/common/run_file.hpp"

namespace {

void report(std::int64_t step) {
  std::printf("committed %lld\n", static_cast<long long>(step));
  std::fflush(stdout);
}

[[noreturn]] void commit_checkpoints(const char* file) {
  for (std::int64_t step = 0;; ++step) {
    suffusion::write_checkpoint(file, suffusion::testing::deterministic_checkpoint(step));
    report(step);
  }
}

[[noreturn]] void append_rows(const char* file) {
  suffusion::RunWriterOptions options;
  options.chunk_rows = 64;
  suffusion::RunWriter writer(file, {"crash-test", "1", "crash", "", 0, 1},
                              {{"row", "-", "row index"}, {"square", "-", "row index squared"}},
                              options);
  for (std::int64_t row = 0;; ++row) {
    const double r = static_cast<double>(row);
    const double values[] = {r, r * r};
    writer.append(0.5 * r, values);
    if (row % 100 == 99) {
      suffusion::Checkpoint checkpoint;
      checkpoint.step = row;
      writer.commit(checkpoint);
      report(row);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "checkpoint") != 0 && std::strcmp(argv[1], "run") != 0)) {
    std::fprintf(stderr, "usage: checkpoint_crash_writer checkpoint|run FILE\n");
    return 2;
  }
  try {
    if (std::strcmp(argv[1], "run") == 0) append_rows(argv[2]);
    commit_checkpoints(argv[2]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "checkpoint_crash_writer: %s\n", error.what());
    return 1;
  }
}
