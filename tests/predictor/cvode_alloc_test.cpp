// CVODE with the model's Jacobian allocates nothing after its first call: this binary
// interposes malloc (allocation_counter.cpp) and counts the calls over the GS-C-5 schedule,
// with restarts at every breakpoint and the onset event's root finding. The same run with
// CVODE's own difference Jacobian would allocate on every Jacobian evaluation.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "suffusion/predictor/element_cvode.hpp"
#include "suffusion/predictor/thesis_cases.hpp"

namespace {

using suffusion::ElementCvode;

suffusion::ElementParams gs_c_5() { return suffusion::thesis_laboratory_params(100e3); }

TEST(CvodeAllocations, NoneAfterTheFirstCall) {
  const suffusion::ElementModel model(gs_c_5());
  const auto schedule = suffusion::GradientSchedule::chang_zhang(600.0, 120.0, 18000.0);
  const suffusion::OutputRequest request{7200.0, 60.0};
  ElementCvode cvode(model, schedule, suffusion::event_probes(request), 1e-8, 1e-12);
  ASSERT_EQ(cvode.advance(60.0), ElementCvode::Stop::reached);  // the first call may set up

  test_support::start_counting();
  int events = 0;
  int restarts = 0;
  ElementCvode::Stop stop = ElementCvode::Stop::reached;
  for (double t = 120.0; t <= 7200.0 && stop != ElementCvode::Stop::error; t += 60.0) {
    stop = cvode.advance(t);
    while (stop == ElementCvode::Stop::event) {
      ++events;
      stop = cvode.advance(t);
    }
    cvode.restart();
    ++restarts;
  }
  const long allocations = test_support::stop_counting();

  EXPECT_EQ(stop, ElementCvode::Stop::reached);
  EXPECT_EQ(events, 1);  // onset: 1 % of the fines eroded
  EXPECT_EQ(restarts, 119);
  EXPECT_GT(cvode.state().mass_loss, 0.01);
  EXPECT_EQ(allocations, 0);
}

TEST(CvodeAllocations, TheCounterSeesSundialsAllocating) {
  const suffusion::ElementModel model(gs_c_5());
  const auto schedule = suffusion::GradientSchedule::chang_zhang(600.0, 120.0, 18000.0);
  test_support::start_counting();
  {
    ElementCvode cvode(model, schedule, {}, 1e-6, 1e-10);
  }
  EXPECT_GT(test_support::stop_counting(), 5);  // context, vector, matrix, solver, memory
}

}  // namespace
