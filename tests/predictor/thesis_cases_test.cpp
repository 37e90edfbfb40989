// The element model on the eleven CFD-DEM cases of thesis Table 6.2 against the statements of
// thesis §6.2.2 that it reproduces: no visible loss at i = 2, little gain from i = 4 to 12, more
// loss at higher stress ratio, less at higher mean stress. (Not reproduced, and so not asserted:
// the thesis places the jump between i = 3 and 4; here it falls between 2 and 3, because the
// permeability doubles as the fines go and lifts the seepage velocity past v_fc; see
// docs/thesis-comparison.md.)
#include <gtest/gtest.h>

#include <map>

#include "suffusion/predictor/element_integrators.hpp"
#include "suffusion/predictor/thesis_cases.hpp"

namespace suffusion {
namespace {

std::map<int, double> final_losses() {
  std::map<int, double> loss;
  for (const ThesisCase& c : thesis_table_6_2_cases) {
    const ElementParams p = thesis_case_params(c);
    EXPECT_FALSE(check(p).has_value()) << "case " << c.number;
    const ElementSeries s = integrate_cvode(ElementModel(p), GradientSchedule::constant(c.gradient),
                                            {c.duration_s, 0.1}, 1e-8, 1e-12);
    EXPECT_TRUE(s.completed) << "case " << c.number << ": " << s.stop_reason;
    loss[c.number] = s.rows.back().mass_loss;
  }
  return loss;
}

TEST(ThesisCases, Table62OrderingsOfSection622) {
  const std::map<int, double> m = final_losses();
  EXPECT_LT(m.at(1), 0.01);                   // i = 2: below 1 % of the fines
  EXPECT_LT(m.at(5) - m.at(3), 0.05 * m.at(3));  // i = 4 -> 12: less than 5 % more
  EXPECT_LT(m.at(3), m.at(9));                // eta 0 < 0.3 < 0.5 < 0.75: more loss
  EXPECT_LT(m.at(9), m.at(10));
  EXPECT_LT(m.at(10), m.at(11));
  EXPECT_GT(m.at(3), m.at(6));                // p' 50 > 100 > 150 > 200 kPa: less loss
  EXPECT_GT(m.at(6), m.at(7));
  EXPECT_GT(m.at(7), m.at(8));
}

}  // namespace
}  // namespace suffusion
