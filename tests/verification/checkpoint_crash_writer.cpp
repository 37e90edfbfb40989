// Child process of checkpoint_crash_test: commits deterministic checkpoints 0, 1, 2, ... to
// the file named in argv[1] as fast as it can and prints "committed K" on stdout after each,
// until it is killed.
#include <cstdio>
#include <exception>

#include "deterministic_checkpoint.hpp"
#include "suffusion/common/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: checkpoint_crash_writer CHECKPOINT.h5\n");
    return 2;
  }
  try {
    for (std::int64_t step = 0;; ++step) {
      suffusion::write_checkpoint(argv[1], suffusion::testing::deterministic_checkpoint(step));
      std::printf("committed %lld\n", static_cast<long long>(step));
      std::fflush(stdout);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "checkpoint_crash_writer: %s\n", error.what());
    return 1;
  }
}
