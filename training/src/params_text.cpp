#include "suffusion/training/params_text.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include "suffusion/common/atomic_file.hpp"

namespace suffusion::training {

namespace {

// FNV-1a over the file's bytes.
std::uint64_t file_checksum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t hash = 1469598103934665603ull;
  char byte = 0;
  while (in.get(byte)) hash = (hash ^ static_cast<unsigned char>(byte)) * 1099511628211ull;
  return hash;
}

}  // namespace

std::string files_with_checksums(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const std::filesystem::path& file : files) {
    char entry[64];
    std::snprintf(entry, sizeof entry, " (%016llx)", static_cast<unsigned long long>(file_checksum(file)));
    text += (text.empty() ? "" : ", ") + file.filename().string() + entry;
  }
  return text;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

const char* undetermined_because(bool at_bound, double standard_error) {
  if (at_bound) return "at its bound";
  if (!std::isfinite(standard_error)) return "without a finite standard error";
  return nullptr;
}

const char* why_not_written(bool converged, bool determined, bool accept_bounds) {
  if (!converged) {
    return "train fit: the local search stopped at its evaluation limit without meeting its tolerance: the fit did "
           "not converge; nothing written";
  }
  if (!determined && !accept_bounds) {
    return "train fit: a parameter lies at its bound or has no finite standard error: the data do not determine "
           "it; nothing written (--accept-bounds writes it anyway, marked)";
  }
  return nullptr;
}

void write_params_file(const std::filesystem::path& file, const std::string& text) {
  replace_atomically(file, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw std::runtime_error("train fit: cannot write " + temporary.string());
  });
}

}  // namespace suffusion::training
