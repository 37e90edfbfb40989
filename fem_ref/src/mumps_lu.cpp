#include "suffusion/fem/mumps_lu.hpp"

#include <dmumps_c.h>

#include <algorithm>
#include <stdexcept>

namespace suffusion::fem {

namespace {

constexpr MUMPS_INT job_init = -1, job_end = -2, job_analyse = 1, job_factorise = 2, job_solve = 3;
constexpr MUMPS_INT use_comm_world = -987654;  // the sequential library's only communicator
constexpr int error_numerically_singular = -10;
// PORD (nested dissection) for the large systems: at 1.1e5 erosion unknowns 1.5 times faster
// than the approximate minimum fill (AMF) and as fast as SCOTCH, which seeds its random numbers
// from the clock. PORD stops the process on graphs too small to dissect, so AMF below this.
constexpr MUMPS_INT ordering_amf = 2, ordering_pord = 4;
constexpr Eigen::Index smallest_dissected = 1000;
constexpr int error_workspace = -9, error_workspace_integer = -8, error_workspace_real = -14;

// ICNTL(k) and INFOG(k) are 1-based in MUMPS' documentation.
MUMPS_INT& icntl(DMUMPS_STRUC_C& m, int k) { return m.icntl[k - 1]; }
MUMPS_INT infog(const DMUMPS_STRUC_C& m, int k) { return m.infog[k - 1]; }

}  // namespace

struct MumpsLU::Instance {
  DMUMPS_STRUC_C mumps{};
  bool symmetric = false, analysed = false;
  std::vector<MUMPS_INT> row, column;  // 1-based coordinates of the analysed pattern
  std::vector<double> value;
  Eigen::VectorXd solution;

  explicit Instance(bool symmetric_indefinite) : symmetric(symmetric_indefinite) {
    mumps.job = job_init;
    mumps.par = 1;                        // the host works (the only process)
    mumps.sym = symmetric ? 2 : 0;        // 2: general symmetric (LDL^T with 2x2 pivots)
    mumps.comm_fortran = use_comm_world;
    dmumps_c(&mumps);
    icntl(mumps, 1) = icntl(mumps, 2) = icntl(mumps, 3) = -1;  // no messages
    icntl(mumps, 4) = 0;
    // The analysis reads the pattern only, so that a run resumed from a checkpoint factorises
    // exactly as the uninterrupted run: no maximum-transversal permutation (MC64 reads the
    // values; the diagonals are structurally nonzero), and row and column scaling computed
    // afresh at each factorisation.
    icntl(mumps, 6) = 0;
    icntl(mumps, 8) = 7;   // simultaneous row and column iterative scaling
    icntl(mumps, 14) = 40; // workspace estimate + 40 % (the pivoting of the erosion rows)
  }
  ~Instance() {
    mumps.job = job_end;
    dmumps_c(&mumps);
  }

  void run(MUMPS_INT job) {
    mumps.job = job;
    dmumps_c(&mumps);
  }
  [[noreturn]] void fail(const char* phase) const {
    throw std::runtime_error(std::string("MUMPS ") + phase + " of " + std::to_string(mumps.n) + " equations (" +
                             std::to_string(mumps.nnz) + " entries) failed: INFOG(1) = " +
                             std::to_string(infog(mumps, 1)) + ", INFOG(2) = " +
                             std::to_string(infog(mumps, 2)));
  }

  Eigen::VectorXd substitute(const Eigen::VectorXd& rhs) {
    solution = rhs;
    mumps.nrhs = 1;
    mumps.lrhs = mumps.n;
    mumps.rhs = solution.data();
    run(job_solve);
    if (infog(mumps, 1) < 0) fail("solve");
    return solution;
  }

  // The coordinates of the matrix (its lower triangle when symmetric); true if the pattern
  // differs from the analysed one.
  bool gather(const Matrix& matrix) {
    std::vector<MUMPS_INT> new_row, new_column;
    new_row.reserve(static_cast<std::size_t>(matrix.nonZeros()));
    new_column.reserve(new_row.capacity());
    value.clear();
    value.reserve(new_row.capacity());
    for (int k = 0; k < matrix.outerSize(); ++k) {
      for (Matrix::InnerIterator it(matrix, k); it; ++it) {
        if (symmetric && it.row() < it.col()) continue;
        new_row.push_back(static_cast<MUMPS_INT>(it.row() + 1));
        new_column.push_back(static_cast<MUMPS_INT>(it.col() + 1));
        value.push_back(it.value());
      }
    }
    const bool changed = new_row != row || new_column != column;
    row.swap(new_row);
    column.swap(new_column);
    return changed;
  }
};

MumpsLU::MumpsLU(Symmetry symmetry) : instance_(std::make_unique<Instance>(symmetry == Symmetry::symmetric_indefinite)) {}
MumpsLU::~MumpsLU() = default;
MumpsLU::MumpsLU(MumpsLU&&) noexcept = default;
MumpsLU& MumpsLU::operator=(MumpsLU&&) noexcept = default;

bool MumpsLU::factorize(const Matrix& matrix) {
  Instance& s = *instance_;
  if (matrix.rows() != matrix.cols()) {
    throw std::invalid_argument("MumpsLU: the matrix is " + std::to_string(matrix.rows()) + " x " +
                                std::to_string(matrix.cols()) + ", not square");
  }
  const bool new_pattern = s.gather(matrix);
  DMUMPS_STRUC_C& m = s.mumps;
  m.n = static_cast<MUMPS_INT>(matrix.rows());
  m.nnz = static_cast<MUMPS_INT8>(s.value.size());
  m.irn = s.row.data();
  m.jcn = s.column.data();
  m.a = s.value.data();
  if (new_pattern || !s.analysed) {
    icntl(m, 7) = matrix.rows() >= smallest_dissected ? ordering_pord : ordering_amf;
    s.run(job_analyse);
    if (infog(m, 1) < 0) s.fail("analysis");
    s.analysed = true;
  }
  for (int attempt = 0;; ++attempt) {
    s.run(job_factorise);
    const int error = infog(m, 1);
    if (error >= 0) return true;
    if (error == error_numerically_singular) return false;
    const bool workspace = error == error_workspace || error == error_workspace_integer || error == error_workspace_real;
    if (!workspace || attempt == 3) s.fail("factorisation");
    icntl(m, 14) *= 2;  // delayed pivots outgrew the estimate: more room and again
  }
}

Eigen::VectorXd MumpsLU::solve(const Eigen::VectorXd& rhs) {
  icntl(instance_->mumps, 10) = 1;  // one step of iterative refinement
  return instance_->substitute(rhs);
}

Eigen::VectorXd MumpsLU::solve_unrefined(const Eigen::VectorXd& rhs) {
  icntl(instance_->mumps, 10) = 0;  // read at the solve phase: may change between solves
  return instance_->substitute(rhs);
}

long MumpsLU::negative_pivots() const { return infog(instance_->mumps, 12); }

}  // namespace suffusion::fem
