// The charts of training/ (suffusion/training/chart.hpp) under the names that `predict`,
// `report` and the FEM run use.
#pragma once

#include "suffusion/training/chart.hpp"

namespace suffusion::cli {

using training::Chart;
using training::ChartSeries;
using training::draw_field_png;
using training::draw_png;
using training::FieldMap;

}  // namespace suffusion::cli
