// Parameter files for the element model (configs/params/*.toml, kind = "element_params"):
// the erosion law (thesis Eqs 6.1, 6.2) and the critical-state model (Eqs 6.31-6.40), in the
// units of the table they come from, with their provenance.
//
// The erosion parameters are written as fitted: [units] names the time unit (s or min), the
// velocity unit (m/s or cm/s) and the unit of m_0 (fraction or percent), and the loader
// converts to SI: lambda_e / time * velocity^-a_e, s / velocity, v_fc * velocity, m_0 * unit.
#pragma once

#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/predictor/critical_state.hpp"
#include "suffusion/predictor/erosion_thesis.hpp"

namespace suffusion {

struct ElementParamsFile {
  std::string name;
  std::string source;  // provenance: where the values come from
  ThesisErosionParams erosion;   // SI
  CriticalStateParams soil;      // SI
};

namespace config {
const SceneSchema& element_params_schema();
}

ElementParamsFile make_element_params(const config::SceneTable& table);

// The tables of a parameter file that hold a set, in SI units: reading them back gives the
// same bits (tests/common checks every shipped parameter file).
std::string erosion_tables(const ThesisErosionParams& params);        // [units] and [erosion]
std::string critical_state_table(const CriticalStateParams& params);  // [critical_state]

}  // namespace suffusion
