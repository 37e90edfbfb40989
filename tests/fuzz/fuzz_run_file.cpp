// Fuzz target: any bytes as a run file. The reader checks the seal and the layout before it
// hands out anything; every refusal is a RunFileError, and reading every part of an accepted
// file must not fail.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "suffusion/common/run_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suffusion;
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("suffusion-fuzz-" + std::to_string(::getpid()) + ".h5");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  try {
    const RunReader run(file);
    for (const std::string& name : run.series_names()) run.series(name);
    run.summary();
    run.complete();
    run.checkpoint();
  } catch (const RunFileError&) {
  }
  return 0;
}
