// make_packing: gap-graded sphere packing generator for the LIGGGHTS / DEM
// throughput benchmark (see tests/bench/liggghts/README.md).
//
// Usage:   make_packing N_TOTAL_APPROX OUT.data [seed] [phi_coarse]
// Build:   g++ -O2 -std=c++17 tests/bench/packing/make_packing.cpp -o /tmp/make_packing
//
// Writes a LAMMPS/LIGGGHTS data file (atom_style sphere/granular, Atoms columns
// `id type diameter density x y z`, SI units) of a non-overlapping gap-graded
// packing in a periodic cube:
//   type 1 = coarse, diameter uniform in [1.80, 2.00] mm
//   type 2 = fine,   diameter uniform in [0.30, 0.33] mm
//   25 % fines by mass, density 2650 kg/m^3 for both.
//
// Method: random sequential addition (RSA) with cell grids.
//   1. Draw the coarse diameters (count chosen from N_TOTAL_APPROX), then draw
//      fine diameters until the fine volume is 1/3 of the coarse volume
//      (25 % by mass, same density) -> total count ~ N_TOTAL_APPROX.
//   2. Box edge L from the coarse target solid fraction phi_coarse
//      (default 0.38, close to the polydisperse RSA jamming limit of ~0.39 and
//      still reached in ~2 s for 100k spheres): L^3 = V_coarse / phi_coarse.
//      Total solid fraction = 4/3 phi_coarse (fines volume = coarse volume / 3).
//   3. Place the coarse spheres (largest first) by RSA. If one cannot be
//      placed within the attempt budget, L grows by 1 % and the coarse RSA
//      restarts (deterministically, same random stream).
//   4. Place the fines by RSA into the voids (checked against coarse and fines).
// The packing has no overlaps; the LIGGGHTS input shrinks the box afterwards
// to create contacts.
//
// Determinism: std::mt19937_64 (its output sequence is fixed by the standard)
// with an explicit 53-bit mantissa formula for uniforms; no
// std::uniform_real_distribution, no libm functions whose rounding differs
// between libraries (the cube root is a bisection). Identical output for a
// given seed with any conforming compiler/standard library on IEEE-754
// doubles (do not build with -ffast-math; -std=c++17 keeps GCC's FP
// contraction off).

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDcMin = 1.80e-3, kDcMax = 2.00e-3;  // coarse diameters [m]
constexpr double kDfMin = 0.30e-3, kDfMax = 0.33e-3;  // fine diameters [m]
constexpr double kDensity = 2650.0;                   // [kg/m^3]
constexpr double kFinesMassFraction = 0.25;
// Cells are a bit larger than the largest diameter so that the contact
// counts for a box shrunk by up to 5 % can be found with a 27-cell search too.
constexpr double kCellSlack = 1.0 / 0.95;

// Uniform double in [0,1) from the top 53 bits: exact and library independent.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // 2^-53
}
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}
inline double sphere_volume(double d) { return kPi / 6.0 * d * d * d; }

// Mean of d^3 for d uniform in [a,b]: (b^4 - a^4) / (4 (b - a)).
double mean_d3(double a, double b) {
  return (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
}

// Cube root by bisection (only + * / and comparisons: bitwise reproducible).
double cube_root(double v) {
  double lo = 0.0, hi = std::max(1.0, v);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid * mid * mid < v) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

struct Sphere {
  double x, y, z, d;
  int type;
};

// Uniform cubic cell grid over a periodic box with head/next linked lists.
class Grid {
 public:
  Grid(double box, double min_cell) : box_(box) {
    n_ = std::max(3, static_cast<int>(std::floor(box / min_cell)));
    h_ = box / n_;
    head_.assign(static_cast<size_t>(n_) * n_ * n_, -1);
  }
  int n() const { return n_; }
  int coord(double x) const {
    int c = static_cast<int>(std::floor(x / h_));
    if (c < 0) c = 0;
    if (c >= n_) c = n_ - 1;
    return c;
  }
  int wrap(int c) const { return (c % n_ + n_) % n_; }
  size_t index(int cx, int cy, int cz) const {
    return (static_cast<size_t>(wrap(cx)) * n_ + wrap(cy)) * n_ + wrap(cz);
  }
  void insert(int id, const Sphere& s) {
    if (static_cast<size_t>(id) >= next_.size()) next_.resize(id + 1, -1);
    const size_t c = index(coord(s.x), coord(s.y), coord(s.z));
    next_[id] = head_[c];
    head_[c] = id;
  }
  void clear() {
    std::fill(head_.begin(), head_.end(), -1);
    next_.clear();
  }
  // Calls f(id) for every sphere stored in the 27 cells around (x,y,z).
  template <class F>
  bool any_near(double x, double y, double z, F&& f) const {
    const int cx = coord(x), cy = coord(y), cz = coord(z);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          for (int id = head_[index(cx + dx, cy + dy, cz + dz)]; id >= 0; id = next_[id])
            if (f(id)) return true;
    return false;
  }

 private:
  double box_;
  int n_;
  double h_;
  std::vector<int> head_;
  std::vector<int> next_;
};

inline double min_image(double d, double box) { return d - box * std::floor(d / box + 0.5); }

inline double dist2(const Sphere& a, double x, double y, double z, double box) {
  const double dx = min_image(a.x - x, box);
  const double dy = min_image(a.y - y, box);
  const double dz = min_image(a.z - z, box);
  return dx * dx + dy * dy + dz * dz;
}

// Pairs with |r_ij| * scale < (d_i + d_j)/2, i.e. pairs that overlap after an
// affine shrink of the box by `scale` (diameters unchanged).
struct ContactStats {
  long long cc = 0, cf = 0, ff = 0;
};

ContactStats count_contacts(const std::vector<Sphere>& coarse, const std::vector<Sphere>& fine,
                            const Grid& gc, const Grid& gf, double box, double scale) {
  ContactStats st;
  const double s2 = scale * scale;
  for (size_t i = 0; i < coarse.size(); ++i) {
    const Sphere& a = coarse[i];
    gc.any_near(a.x, a.y, a.z, [&](int j) {
      if (static_cast<size_t>(j) <= i) return false;
      const double r = 0.5 * (a.d + coarse[j].d);
      if (dist2(coarse[j], a.x, a.y, a.z, box) * s2 < r * r) ++st.cc;
      return false;
    });
  }
  for (size_t i = 0; i < fine.size(); ++i) {
    const Sphere& a = fine[i];
    gc.any_near(a.x, a.y, a.z, [&](int j) {
      const double r = 0.5 * (a.d + coarse[j].d);
      if (dist2(coarse[j], a.x, a.y, a.z, box) * s2 < r * r) ++st.cf;
      return false;
    });
    gf.any_near(a.x, a.y, a.z, [&](int j) {
      if (static_cast<size_t>(j) <= i) return false;
      const double r = 0.5 * (a.d + fine[j].d);
      if (dist2(fine[j], a.x, a.y, a.z, box) * s2 < r * r) ++st.ff;
      return false;
    });
  }
  return st;
}

void usage() {
  std::fprintf(stderr,
               "usage: make_packing N_TOTAL_APPROX OUT.data [seed=1] [phi_coarse=0.38]\n"
               "  gap-graded periodic packing: coarse d in [1.8,2.0] mm, fines d in [0.30,0.33] mm,\n"
               "  25 %% fines by mass, density 2650 kg/m^3, LIGGGHTS atom_style sphere data file.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 5) {
    usage();
    return 2;
  }
  const long long n_target = std::atoll(argv[1]);
  const std::string out_path = argv[2];
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1ULL;
  const double phi_coarse_target = argc > 4 ? std::atof(argv[4]) : 0.38;
  if (n_target < 10 || phi_coarse_target <= 0.0 || phi_coarse_target >= 0.5) {
    usage();
    return 2;
  }

  std::mt19937_64 rng(seed);

  // --- 1. particle counts and diameters -------------------------------------------------
  // Per coarse sphere there are (f/(1-f)) * <d_c^3>/<d_f^3> fines on average.
  const double fines_per_coarse = kFinesMassFraction / (1.0 - kFinesMassFraction) *
                                  mean_d3(kDcMin, kDcMax) / mean_d3(kDfMin, kDfMax);
  long long n_coarse = static_cast<long long>(std::floor(n_target / (1.0 + fines_per_coarse) + 0.5));
  if (n_coarse < 1) n_coarse = 1;

  std::vector<double> dc(static_cast<size_t>(n_coarse));
  double vol_coarse = 0.0;
  for (auto& d : dc) {
    d = uniform(rng, kDcMin, kDcMax);
    vol_coarse += sphere_volume(d);
  }
  const double vol_fine_target = vol_coarse * kFinesMassFraction / (1.0 - kFinesMassFraction);
  std::vector<double> df;
  df.reserve(static_cast<size_t>(n_coarse * fines_per_coarse * 1.05) + 16);
  double vol_fine = 0.0;
  for (;;) {
    const double d = uniform(rng, kDfMin, kDfMax);
    const double v = sphere_volume(d);
    if (vol_fine + 0.5 * v > vol_fine_target) break;  // nearest to the target
    df.push_back(d);
    vol_fine += v;
  }
  // Largest first: RSA of a polydisperse set packs better this way.
  std::sort(dc.begin(), dc.end(), [](double a, double b) { return a > b; });
  std::sort(df.begin(), df.end(), [](double a, double b) { return a > b; });

  // --- 2./3. coarse RSA ----------------------------------------------------------------
  double box = cube_root(vol_coarse / phi_coarse_target);
  const long long kCoarseAttempts = 2000000;  // per sphere before the box is enlarged
  const long long kFineAttempts = 20000000;   // per sphere (never reached in practice)
  std::vector<Sphere> coarse;
  long long coarse_tries_total = 0;
  int enlargements = 0;
  for (;;) {
    coarse.clear();
    Grid gc(box, kDcMax * kCellSlack);
    bool ok = true;
    for (size_t i = 0; i < dc.size() && ok; ++i) {
      const double d = dc[i];
      bool placed = false;
      for (long long t = 0; t < kCoarseAttempts; ++t) {
        ++coarse_tries_total;
        const double x = box * uniform01(rng), y = box * uniform01(rng), z = box * uniform01(rng);
        const bool hit = gc.any_near(x, y, z, [&](int j) {
          const double r = 0.5 * (d + coarse[j].d);
          return dist2(coarse[j], x, y, z, box) < r * r;
        });
        if (!hit) {
          coarse.push_back({x, y, z, d, 1});
          gc.insert(static_cast<int>(coarse.size() - 1), coarse.back());
          placed = true;
          break;
        }
      }
      ok = placed;
    }
    if (ok) break;
    std::printf("coarse RSA stalled at %zu/%lld spheres (phi_c=%.4f); enlarging box by 1%%\n",
                coarse.size(), n_coarse, vol_coarse / (box * box * box));
    box *= 1.01;
    ++enlargements;
  }
  Grid gc(box, kDcMax * kCellSlack);
  for (size_t i = 0; i < coarse.size(); ++i) gc.insert(static_cast<int>(i), coarse[i]);

  // --- 4. fines RSA into the voids ------------------------------------------------------
  Grid gf(box, kDfMax * kCellSlack);
  std::vector<Sphere> fine;
  fine.reserve(df.size());
  long long fine_tries_total = 0;
  for (const double d : df) {
    bool placed = false;
    for (long long t = 0; t < kFineAttempts; ++t) {
      ++fine_tries_total;
      const double x = box * uniform01(rng), y = box * uniform01(rng), z = box * uniform01(rng);
      const bool hit_c = gc.any_near(x, y, z, [&](int j) {
        const double r = 0.5 * (d + coarse[j].d);
        return dist2(coarse[j], x, y, z, box) < r * r;
      });
      if (hit_c) continue;
      const bool hit_f = gf.any_near(x, y, z, [&](int j) {
        const double r = 0.5 * (d + fine[j].d);
        return dist2(fine[j], x, y, z, box) < r * r;
      });
      if (hit_f) continue;
      fine.push_back({x, y, z, d, 2});
      gf.insert(static_cast<int>(fine.size() - 1), fine.back());
      placed = true;
      break;
    }
    if (!placed) {
      std::fprintf(stderr, "error: could not place fine sphere %zu of %zu\n", fine.size() + 1,
                   df.size());
      return 1;
    }
  }

  // --- write the data file --------------------------------------------------------------
  std::FILE* fp = std::fopen(out_path.c_str(), "w");
  if (!fp) {
    std::perror(out_path.c_str());
    return 1;
  }
  const size_t n_total = coarse.size() + fine.size();
  std::fprintf(fp,
               "LIGGGHTS data file: gap-graded periodic packing (make_packing N=%lld seed=%" PRIu64
               " phi_coarse_target=%.4f)\n\n",
               n_target, seed, phi_coarse_target);
  std::fprintf(fp, "%zu atoms\n2 atom types\n\n", n_total);
  std::fprintf(fp, "0.0 %.12e xlo xhi\n0.0 %.12e ylo yhi\n0.0 %.12e zlo zhi\n\n", box, box, box);
  std::fprintf(fp, "Atoms\n\n");
  long long id = 0;
  for (const auto* set : {&coarse, &fine})
    for (const Sphere& s : *set)
      std::fprintf(fp, "%lld %d %.9e %.1f %.12e %.12e %.12e\n", ++id, s.type, s.d, kDensity, s.x,
                   s.y, s.z);
  if (std::fclose(fp) != 0) {
    std::perror(out_path.c_str());
    return 1;
  }

  // --- report ---------------------------------------------------------------------------
  const double vbox = box * box * box;
  std::printf("make_packing: seed=%" PRIu64 " target N=%lld phi_coarse_target=%.4f\n", seed,
              n_target, phi_coarse_target);
  std::printf("  coarse (type 1): %zu spheres, d in [%.2f, %.2f] mm\n", coarse.size(), kDcMin * 1e3,
              kDcMax * 1e3);
  std::printf("  fine   (type 2): %zu spheres, d in [%.2f, %.2f] mm\n", fine.size(), kDfMin * 1e3,
              kDfMax * 1e3);
  std::printf("  total          : %zu spheres\n", n_total);
  std::printf("  box edge L     : %.6f mm (periodic x/y/z), box enlargements: %d\n", box * 1e3,
              enlargements);
  std::printf("  solid fraction : %.4f  (coarse %.4f + fines %.4f)\n", (vol_coarse + vol_fine) / vbox,
              vol_coarse / vbox, vol_fine / vbox);
  std::printf("  fines mass fraction: %.4f\n", vol_fine / (vol_coarse + vol_fine));
  std::printf("  RSA attempts   : coarse %lld, fines %lld\n", coarse_tries_total, fine_tries_total);
  for (const double s : {1.0, 0.99, 0.98}) {
    const ContactStats st = count_contacts(coarse, fine, gc, gf, box, s);
    const long long tot = st.cc + st.cf + st.ff;
    std::printf("  overlapping pairs after box scale %.2f: %lld (cc %lld, cf %lld, ff %lld), "
                "%.3f contacts/particle\n",
                s, tot, st.cc, st.cf, st.ff, 2.0 * tot / static_cast<double>(n_total));
  }
  std::printf("  wrote %s\n", out_path.c_str());
  return 0;
}
