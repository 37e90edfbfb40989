// The `element` scene: a triaxial suffusion test on one soil element (the thesis' unit-cell
// model, Ch. 6.3-6.4) at constant effective stresses under a hydraulic-gradient schedule.
//
// Keys, units and ranges are declared once in element_scene.cpp; `suffusion keys element`
// prints them. The struct below holds them in SI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suffusion/common/config.hpp"
#include "suffusion/predictor/gradient_schedule.hpp"
#include "suffusion/predictor/element_model.hpp"

namespace suffusion {

struct ElementScene {
  std::string name;
  std::string description;
  std::int64_t seed = 0;
  std::string parameters_file;          // element_params file; empty: thesis Table 6.4

  // The element's initial state, permeability and failure strain (element_parameters and
  // permeability_parameters of suffusion/predictor/parameter_tables.hpp); its erosion law and
  // critical-state model come from the parameter file.
  ElementParams element;
  double solid_density_kg_m3 = 0.0;     // rho_s

  GradientSchedule gradient;            // i(t) [-], t in s

  double onset_mass_loss = 0.01;        // events reported by the prediction
  double alarm_mass_loss = 0.0;         // NaN: none
  double alarm_axial_strain = 0.0;      // NaN: none

  double end_time_s = 0.0;
  double output_interval_s = 0.0;
  std::string run_file;                 // where the run file goes
  std::string scene_toml;               // the scene file, verbatim (provenance)

  double mean_stress_Pa() const { return element.confining_stress_Pa + element.deviatoric_stress_Pa / 3.0; }
  double stress_ratio() const { return element.deviatoric_stress_Pa / mean_stress_Pa(); }  // eta = q/p'
};

namespace config {
const SceneSchema& element_schema();
}

// The typed scene from a table validated against element_schema().
ElementScene make_element_scene(const config::SceneTable& table);

}  // namespace suffusion
