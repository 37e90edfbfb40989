// Fuzz target: any bytes as a sweep catalogue (CSV) that `train fit` reads; a refusal is
// std::invalid_argument naming the file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "suffusion/training/run_cases.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("suffusion-fuzz-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  try {
    suffusion::training::catalogue_run_files(file);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
