#include "suffusion/fem/gmres.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "suffusion/common/format.hpp"

namespace suffusion::fem {

namespace {

// The rotation that zeroes b in (a, b): c a + s b = r, -s a + c b = 0.
void givens(double a, double b, double& c, double& s) {
  const double r = std::hypot(a, b);
  c = r > 0.0 ? a / r : 1.0;
  s = r > 0.0 ? b / r : 0.0;
}

}  // namespace

GmresReport gmres(const LinearOperator& apply_A, const LinearOperator& apply_M_inverse, const Eigen::VectorXd& b,
                  Eigen::VectorXd& x, const GmresSettings& settings) {
  if (!(settings.restart >= 1 && settings.max_iterations >= 0 && settings.relative_tolerance > 0.0)) {
    throw std::invalid_argument("gmres: restart " + std::to_string(settings.restart) + ", max_iterations " +
                                std::to_string(settings.max_iterations) + ", relative_tolerance " +
                                format_number(settings.relative_tolerance) +
                                "; accepted restart >= 1, max_iterations >= 0, relative_tolerance > 0");
  }
  const Eigen::Index n = b.size();
  if (x.size() == 0) x = Eigen::VectorXd::Zero(n);
  if (x.size() != n) {
    throw std::invalid_argument("gmres: the initial guess has " + std::to_string(x.size()) + " entries, the right-hand side " +
                                std::to_string(n));
  }

  GmresReport report;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    report.converged = true;
    return report;
  }
  const int m = settings.restart;
  Eigen::MatrixXd V(n, m + 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cosine(m), sine(m), g(m + 1), w(n), z(n), r(n);
  for (;;) {
    apply_A(x, w);
    r = b - w;
    const double beta = r.norm();
    report.relative_residual = beta / b_norm;
    report.converged = report.relative_residual <= settings.relative_tolerance;
    if (report.converged || report.iterations >= settings.max_iterations) return report;

    V.col(0) = r / beta;
    g.setZero();
    g[0] = beta;
    int j = 0;
    while (j < m && report.iterations < settings.max_iterations) {
      apply_M_inverse(V.col(j), z);
      apply_A(z, w);
      ++report.iterations;
      for (int i = 0; i <= j; ++i) {
        H(i, j) = w.dot(V.col(i));
        w -= H(i, j) * V.col(i);
      }
      const double next = w.norm();
      H(j + 1, j) = next;
      if (next > 0.0) V.col(j + 1) = w / next;
      for (int i = 0; i < j; ++i) {
        const double upper = H(i, j), lower = H(i + 1, j);
        H(i, j) = cosine[i] * upper + sine[i] * lower;
        H(i + 1, j) = -sine[i] * upper + cosine[i] * lower;
      }
      givens(H(j, j), H(j + 1, j), cosine[j], sine[j]);
      H(j, j) = cosine[j] * H(j, j) + sine[j] * H(j + 1, j);
      H(j + 1, j) = 0.0;
      g[j + 1] = -sine[j] * g[j];
      g[j] *= cosine[j];
      ++j;
      // |g[j]| is the residual norm of the least-squares solution; next == 0: the Krylov space
      // holds the solution (a lucky breakdown).
      if (std::abs(g[j]) <= settings.relative_tolerance * b_norm || next == 0.0) break;
    }
    const Eigen::VectorXd y = H.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    apply_M_inverse(V.leftCols(j) * y, z);
    x += z;
  }
}

}  // namespace suffusion::fem
