// A hydraulic-gradient schedule i(t): piecewise linear between breakpoints, zero before the
// first. Stages start with a linear ramp from the previous level and then hold their level.
#pragma once

#include <vector>

#include "suffusion/predictor/parameter_check.hpp"

namespace suffusion {

struct GradientBreakpoint {
  double time_s;
  double gradient;  // i [-], positive along the flow
};

class GradientSchedule {
 public:
  GradientSchedule() = default;
  // Breakpoints with non-decreasing times; two at the same time make a jump. Other breakpoints
  // throw std::invalid_argument, or abort in a build without exceptions (SUFFUSION_EMBEDDED),
  // where check() is the way to find out first.
  explicit GradientSchedule(std::vector<GradientBreakpoint> breakpoints);
  // The first breakpoint the constructor rejects, without throwing.
  static ParameterCheck check(const std::vector<GradientBreakpoint>& breakpoints);

  // Stages: stage k starts at start_s[k] and ramps linearly to level[k] over ramp_s
  // (ramp_s = 0 jumps). Requires strictly increasing starts spaced by more than ramp_s, and
  // rejects others as the constructor does.
  static GradientSchedule from_stages(const std::vector<double>& start_s,
                                      const std::vector<double>& level, double ramp_s);
  // The first problem that from_stages rejects, without throwing.
  static ParameterCheck check_stages(const std::vector<double>& start_s,
                                     const std::vector<double>& level, double ramp_s);

  // The laboratory schedule of Chang & Zhang (thesis §6.4.1, Fig 6.11): stages of
  // `stage_s`, each ramped over its first `ramp_s`, levels rising by 0.15 up to 1.0, by 0.25
  // up to 2.0 and by 0.5 beyond (a step that would pass 1.0 or 2.0 stops there), for as many
  // stages as fit in [0, end_s].
  static GradientSchedule chang_zhang(double stage_s, double ramp_s, double end_s);

  // The CFD-DEM schedule of thesis §3.2.2 (Fig 3.5): from i = 0.1 at t = 0 rising by 0.1 per
  // `stage_s` (0.5 s there) up to 0.5, by 0.15 up to 1.1, by 0.3 up to 2.0 and by 0.5 up to 10,
  // then held. Linear in between: the times the thesis quotes for sample T4 (i = 0.36 at 1.3 s,
  // 1.82 at 5.2 s, 7.2 at 10.7 s) lie on these ramps, not on steps.
  static GradientSchedule cfd_dem_staged(double stage_s);

  static GradientSchedule constant(double gradient);

  double at(double time_s) const;  // right limit at a jump
  const std::vector<GradientBreakpoint>& breakpoints() const { return breakpoints_; }

 private:
  std::vector<GradientBreakpoint> breakpoints_;
};

}  // namespace suffusion
