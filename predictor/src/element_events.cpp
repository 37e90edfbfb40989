// The events of an output request (element_integrators.hpp).
#include <cmath>

#include "suffusion/predictor/element_integrators.hpp"

namespace suffusion {

std::vector<EventProbe> event_probes(const OutputRequest& out) {
  std::vector<EventProbe> probes{{"onset", out.onset_mass_loss, false}};
  if (std::isfinite(out.alarm_mass_loss)) probes.push_back({"mass_loss_threshold", out.alarm_mass_loss, false});
  if (std::isfinite(out.alarm_axial_strain)) {
    probes.push_back({"axial_strain_threshold", out.alarm_axial_strain, true});
  }
  return probes;
}

double event_value(const EventProbe& probe, const ElementModel& model, const ElementState& y) {
  const double value = probe.axial ? model.response(y, 0.0).axial_strain : y.mass_loss;
  return value - probe.threshold;
}

}  // namespace suffusion
