// The five-field erosion element: its Jacobian against central finite differences of its
// residual on random states and distorted geometries, block by block (relative error <= 1e-6
// of the block's largest entry), for both permeability laws, with an outflow side, and for the
// linear-elastic and the critical-state skeleton; the plastic shear strain of a step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "suffusion/fem/critical_state_skeleton.hpp"
#include "suffusion/fem/erosion_element.hpp"

namespace suffusion::fem {
namespace {

ErosionMaterial test_material(PermeabilityLaw law) {
  ErosionMaterial m;
  m.skeleton = {2.0e7, 0.3};
  m.permeability = {law, 7.5e-5, 0.9, 3.0, 2.0};
  // lambda_e so large that dt n_hat is about 1e-2 at these fluxes: the erosion terms then
  // weigh in the Jacobian as much as the storage terms.
  m.erosion = {3.0e5, 2.0, 0.5, 30.0e3, 0.2};
  m.fines_dispersion_m2_s = 1e-6;
  m.dispersivity_m = 0.3;
  return m;
}

// Block names in the local order of the fields.
int field_of(int dof) { return dof < 16 ? 0 : 1 + std::min((dof - 16) % erosion_corner_fields, 3); }
const char* field_name(int f) {
  static const char* names[] = {"u", "p_w", "phi", "c", "q"};
  return names[f];
}

TEST(ErosionElement, JacobianMatchesFiniteDifferences) {
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 3600.0;
  for (const PermeabilityLaw law : {PermeabilityLaw::fines_content, PermeabilityLaw::porosity}) {
    const ErosionMaterial m = test_material(law);
    for (int sample = 0; sample < 6; ++sample) {
      NodeCoordinates x;
      for (int a = 0; a < 8; ++a) {
        x.col(a) = 0.5 * (reference_nodes()[static_cast<std::size_t>(a)] + Eigen::Vector2d(1.0, 1.0)) +
                   0.08 * Eigen::Vector2d(u(random), u(random));
      }
      ErosionVector now, old;
      for (int k = 0; k < 16; ++k) now[k] = 1e-3 * u(random);
      for (int a = 0; a < 4; ++a) {
        now[erosion_dof(a, pore_pressure)] = 2e4 * u(random);
        now[erosion_dof(a, porosity)] = 0.40 + 0.03 * u(random);
        now[erosion_dof(a, concentration)] = 0.02 + 0.015 * u(random);
        now[erosion_dof(a, flux_x)] = 1e-5 * u(random);
        now[erosion_dof(a, flux_y)] = 1e-5 + 5e-6 * u(random);  // out through side 0 (y = 0)
      }
      old = now;
      for (int k = 0; k < erosion_element_dofs; ++k) old[k] -= 0.01 * now[k] * u(random);
      // Odd samples: the critical-state skeleton's tangent at the point's stress (unsymmetric:
      // dilatancy and the stress-ratio coupling); even ones linear elasticity.
      ErosionPointState initial;
      for (SkeletonPoint& point : initial) {
        point.effective_stress_Pa = Eigen::Vector3d(-4e4, -6e4, 1e4 * u(random));
        point.out_of_plane_stress_Pa = -5e4;
        point.tangent_Pa = sample % 2 ? critical_state_tangent(thesis_table_7_1_critical_state(), point.effective_stress_Pa,
                                                               point.out_of_plane_stress_Pa, 0.6, 0.35, 1e3)
                                      : elastic_tangent(m.skeleton);
        point.suffusion_strain_increment = 1e-4 * Eigen::Vector3d(u(random), u(random), u(random));
        point.mean_stress_Pa = 5e4 + 1e4 * u(random);
        point.volume_ratio = 1.0 + 1e-3 * u(random);
        point.bulk_modulus_Pa = tangent_bulk_modulus(point.tangent_Pa);
      }
      const unsigned outflow = 0b0001;
      const ErosionElementSystem system = erosion_element(x, m, now, old, dt, initial, outflow);
      ErosionMatrix numeric;
      for (int j = 0; j < erosion_element_dofs; ++j) {
        const double h = 1e-6 * std::max(std::abs(now[j]), field_of(j) == 0 ? 1e-3 : field_of(j) == 1 ? 1e4 : 1e-5);
        ErosionVector plus = now, minus = now;
        plus[j] += h;
        minus[j] -= h;
        numeric.col(j) = (erosion_element(x, m, plus, old, dt, initial, outflow).residual -
                          erosion_element(x, m, minus, old, dt, initial, outflow).residual) /
                         (2.0 * h);
      }
      // Per block (row field, column field): largest error over the block's largest entry.
      double block_max[5][5] = {}, block_error[5][5] = {};
      for (int i = 0; i < erosion_element_dofs; ++i) {
        for (int j = 0; j < erosion_element_dofs; ++j) {
          const int r = field_of(i), c = field_of(j);
          block_max[r][c] = std::max(block_max[r][c], std::abs(numeric(i, j)));
          block_error[r][c] = std::max(block_error[r][c], std::abs(numeric(i, j) - system.jacobian(i, j)));
        }
      }
      for (int r = 0; r < 5; ++r) {
        double row_max = 0.0;
        for (int c = 0; c < 5; ++c) row_max = std::max(row_max, block_max[r][c]);
        for (int c = 0; c < 5; ++c) {
          // A block that is zero must be zero to 1e-9 of its rows' scale.
          const double scale = std::max(block_max[r][c], 1e-3 * row_max);
          EXPECT_LE(block_error[r][c], 1e-6 * scale)
              << "block d R(" << field_name(r) << ") / d " << field_name(c) << ", law " << static_cast<int>(law)
              << ", sample " << sample << ": largest entry " << block_max[r][c];
        }
      }
    }
  }
}

// The plastic shear strain of a step: none for a stress increment that linear elasticity gives
// the strain increment; for one that leaves out a strain of erosion, that strain's equivalent
// shear strain (engineering shear gamma: gamma / sqrt 3; an in-plane volumetric strain also has
// a deviator in plane strain: the out-of-plane strain stays zero).
TEST(ErosionElement, PlasticShearStrainIsTheStrainElasticityDoesNotRecover) {
  const LinearElasticity elastic{2.0e7, 0.3};
  const SkeletonPoint point = elastic_point(elastic);
  const SkeletonTangent C = elastic_tangent(elastic);
  const auto stress_for = [&C](const Eigen::Vector3d& strain) {
    const Eigen::Vector4d ds = C * strain;
    return PointStressState{ds.head<3>(), ds[3]};
  };
  const Eigen::Vector3d strain(3e-4, -1e-4, 2e-4);
  EXPECT_NEAR(plastic_shear_increment(strain, stress_for(strain), point), 0.0, 1e-12 * strain.norm());

  const double gamma = 5e-4;
  const Eigen::Vector3d shear_of_erosion(0.0, 0.0, gamma);
  EXPECT_NEAR(plastic_shear_increment(strain, stress_for(strain - shear_of_erosion), point), gamma / std::sqrt(3.0),
              1e-12 * gamma);
  // eps_xx = eps_yy = v/2, eps_zz = 0: deviator (v/6, v/6, -v/3), equivalent shear v/3.
  const double v = 4e-4;
  const Eigen::Vector3d volume_of_erosion(0.5 * v, 0.5 * v, 0.0);
  EXPECT_NEAR(plastic_shear_increment(strain, stress_for(strain - volume_of_erosion), point), v / 3.0, 1e-12 * v);
  EXPECT_NEAR(equivalent_shear_strain(volume_of_erosion, 0.0), v / 3.0, 1e-15);
}

}  // namespace
}  // namespace suffusion::fem
