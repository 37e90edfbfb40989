// The laboratory tests GS-C-1, 5, 6 of thesis §6.4 (Fig 6.14) with the Table 6.4 parameters,
// against the statements of §6.4.2 the element model reproduces: strains grow with the stress
// ratio; the final mass loss the erosion tends to (m_inf, "the final eroded mass at the
// stable stage") grows with it; the permeability rises as the fines go. Not reproduced, and
// so not asserted: the eroded mass by a given time does not grow with the stress ratio
// (GS-C-1 loses most, the rate factor (p'/p_ref)^b_e slows the sheared samples), and GS-C-6
// fails at 137 min (docs/thesis-comparison.md).
#include <gtest/gtest.h>

#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/thesis_cases.hpp"

namespace suffusion {
namespace {

constexpr double minute = 60.0;

ElementSeries laboratory_test(double q_Pa) {
  const GradientSchedule schedule = GradientSchedule::chang_zhang(10 * minute, 2 * minute, 300 * minute);
  return integrate_rk4(ElementModel(thesis_laboratory_params(q_Pa)), schedule, {300 * minute, minute}, 60.0);
}

TEST(ThesisLaboratory, Fig614OrderingsOfSection642) {
  const ElementSeries gs_c_1 = laboratory_test(0.0);
  const ElementSeries gs_c_5 = laboratory_test(100e3);
  const ElementSeries gs_c_6 = laboratory_test(150e3);
  const std::size_t at_120_min = 120;  // before GS-C-6 fails
  ASSERT_GT(gs_c_6.rows.size(), at_120_min);
  const ElementResponse& r1 = gs_c_1.rows[at_120_min];
  const ElementResponse& r5 = gs_c_5.rows[at_120_min];
  const ElementResponse& r6 = gs_c_6.rows[at_120_min];
  // eta = 0, 1.2, 1.5: more axial strain, a larger final loss.
  EXPECT_LT(r1.axial_strain, r5.axial_strain);
  EXPECT_LT(r5.axial_strain, r6.axial_strain);
  EXPECT_LT(r1.final_mass_loss, r5.final_mass_loss);
  EXPECT_LT(r5.final_mass_loss, r6.final_mass_loss);
  // Permeability rises with the erosion in every test.
  for (const ElementSeries* s : {&gs_c_1, &gs_c_5, &gs_c_6}) {
    for (std::size_t r = 1; r < s->rows.size(); ++r) {
      ASSERT_GE(s->rows[r].permeability_m_s, s->rows[r - 1].permeability_m_s) << r;
    }
    EXPECT_GT(s->rows.back().permeability_m_s, 1.2 * s->rows.front().permeability_m_s);
  }
  // The isotropic and the q = 100 kPa tests hold to the end.
  EXPECT_TRUE(gs_c_1.completed);
  EXPECT_TRUE(gs_c_5.completed);
}

}  // namespace
}  // namespace suffusion
