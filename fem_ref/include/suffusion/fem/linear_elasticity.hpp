// Isotropic linear elasticity of the soil skeleton in plane strain (Voigt xx, yy, xy with the
// engineering shear strain; tension positive, as everywhere inside the FEM).
#pragma once

#include <Eigen/Core>

namespace suffusion::fem {

struct LinearElasticity {
  double young_modulus_Pa = 1e7;
  double poisson_ratio = 0.3;

  double shear_modulus_Pa() const { return young_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }
  // K = E / (3 (1 - 2 nu)): in plane strain the mean stress sigma_m = (sxx + syy + szz) / 3
  // changes by K eps_v, eps_v = exx + eyy.
  double bulk_modulus_Pa() const { return young_modulus_Pa / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  // Constrained (oedometric) modulus M = 2G (1 - nu) / (1 - 2 nu).
  double constrained_modulus_Pa() const {
    return 2.0 * shear_modulus_Pa() * (1.0 - poisson_ratio) / (1.0 - 2.0 * poisson_ratio);
  }
  Eigen::Matrix3d plane_strain_stiffness_Pa() const {
    const double nu = poisson_ratio;
    const double c = young_modulus_Pa / ((1.0 + nu) * (1.0 - 2.0 * nu));
    Eigen::Matrix3d D;
    D << c * (1.0 - nu), c * nu, 0.0,
         c * nu, c * (1.0 - nu), 0.0,
         0.0, 0.0, c * (1.0 - 2.0 * nu) / 2.0;
    return D;
  }
  bool valid() const { return young_modulus_Pa > 0.0 && poisson_ratio > -1.0 && poisson_ratio < 0.5; }
};

}  // namespace suffusion::fem
