// Charts as PNG files, drawn by gnuplot (Debian package gnuplot-nox). The caller writes the
// data as CSV beside the chart; gnuplot's own data and script files are removed after a
// successful drawing and kept, for inspection, when it fails.
#pragma once

#include <string>
#include <vector>

namespace suffusion::training {

struct ChartSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  bool points = false;  // marks only (a scatter); else lines, with marks when sparse
  int colour = 0;       // gnuplot line type: series with the same one share a colour; 0: the next
};

struct Chart {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<ChartSeries> series;
  std::string key_position = "top right";  // gnuplot's: where the legend goes
};

// A scalar field at scattered points (mesh nodes), drawn as coloured marks.
struct FieldMap {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string value_label;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> value;
};

// Writes PNG_PATH from `chart`; throws std::runtime_error naming the command when gnuplot is
// missing or fails.
void draw_png(const Chart& chart, const std::string& png_path);
void draw_field_png(const FieldMap& map, const std::string& png_path);

}  // namespace suffusion::training
