// The `report thesis` step: the thesis' CFD-DEM cases of Table 6.2 and its laboratory tests
// GS-C-1, 5, 6 (§6.4) as element runs, with the thesis' parameter sets (predictor/thesis_cases.hpp):
//  - OUT_DIR/thesis-table6-2.csv and .png: each case's final mass loss, permeability ratio and
//    axial strain, and m_e(t) of each;
//  - OUT_DIR/thesis-laboratory.csv and -{mass-loss,permeability,axial-strain}.png: the tests'
//    series (after Fig 6.14), the Chang & Zhang schedule, RK4 at 1-min steps.
#pragma once

#include <iosfwd>
#include <string>

namespace suffusion::training {

// Writes both and prints their Markdown tables and the files written to `out`. Throws BadInput
// when a CSV cannot be written.
void report_thesis(const std::string& out_dir, std::ostream& out);

}  // namespace suffusion::training
