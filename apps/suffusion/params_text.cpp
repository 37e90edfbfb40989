#include "params_text.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "suffusion/common/atomic_file.hpp"

namespace suffusion::cli {

namespace {

constexpr double degree = 3.141592653589793238462643383279502884 / 180.0;

// FNV-1a over the file's bytes.
std::uint64_t file_checksum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t hash = 1469598103934665603ull;
  char byte = 0;
  while (in.get(byte)) hash = (hash ^ static_cast<unsigned char>(byte)) * 1099511628211ull;
  return hash;
}

}  // namespace

std::string toml_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string erosion_tables(const ThesisErosionParams& p) {
  return "[units]\ntime = \"s\"\nvelocity = \"m/s\"\nmass_loss = \"fraction\"\n\n[erosion]\nlambda_e = " +
         toml_number(p.rate_coefficient) + "\na_e = " + toml_number(p.velocity_exponent) + "\nb_e = " +
         toml_number(p.stress_exponent) + "\np_ref = " + toml_number(p.reference_stress_Pa / 1e3) + "  # kPa\nm_0 = " +
         toml_number(p.max_final_loss) + "\nL_1 = " + toml_number(p.stress_coefficient) + "\nL_2 = " +
         toml_number(p.stress_ratio_coefficient) + "\nc_e = " + toml_number(p.stress_ratio_exponent) +
         "\nonset_steepness = " + toml_number(p.onset_steepness_s_m) + "  # s/m\nv_fc = " +
         toml_number(p.critical_velocity_m_s) + "  # m/s\n";
}

std::string critical_state_table(const CriticalStateParams& s) {
  return "[critical_state]\nK_0 = " + toml_number(s.bulk_modulus_ref_Pa / 1e6) + "  # MPa\nG_0 = " +
         toml_number(s.shear_modulus_ref_Pa / 1e6) + "  # MPa\nn = " + toml_number(s.elastic_exponent) + "\nn_p = " +
         toml_number(s.peak_interlocking) + "\nn_d = " + toml_number(s.dilatancy_interlocking) + "\nA_d = " +
         toml_number(s.dilatancy_magnitude) + "\nd = " + toml_number(s.dilatancy_rate) + "\nphi_c = " +
         toml_number(s.critical_friction_angle / degree) + "  # deg\ne_hc_cr0 = " +
         toml_number(s.coarse_critical_void_ratio) + "\ne_hf_cr0 = " + toml_number(s.fine_critical_void_ratio) +
         "\nlambda = " + toml_number(s.csl_slope) + "\nxi = " + toml_number(s.csl_exponent) + "\na = " +
         toml_number(s.fines_filling) + "\nm = " + toml_number(s.size_ratio_exponent) + "\nzeta = " +
         toml_number(s.transition_sharpness) + "\nf_th = " + toml_number(s.threshold_fines_content) + "\nR_d = " +
         toml_number(s.size_ratio) + "\n";
}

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

bool may_write_fit(bool converged, bool determined, bool accept_bounds) {
  if (!converged) {
    std::cerr << "suffusion: train fit: the local search stopped at its evaluation limit without meeting its "
                 "tolerance: the fit did not converge; nothing written\n";
    return false;
  }
  if (!determined && !accept_bounds) {
    std::cerr << "suffusion: train fit: a parameter lies at its bound or has no finite standard error: the data do not "
                 "determine it; nothing written (--accept-bounds writes it anyway, marked)\n";
    return false;
  }
  return true;
}

void write_params_file(const std::filesystem::path& file, const std::string& text) {
  replace_atomically(file, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw std::runtime_error("train fit: cannot write " + temporary.string());
  });
}

}  // namespace suffusion::cli
