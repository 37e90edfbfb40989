// Charts as PNG files, drawn by gnuplot (Debian package gnuplot-nox) from CSV data that is
// kept beside them. A missing gnuplot is reported, and the CSV is still written.
#pragma once

#include <string>
#include <vector>

namespace suffusion::cli {

struct ChartSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
};

struct Chart {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<ChartSeries> series;
};

// Writes PNG_PATH from `chart` (the data goes to PNG_PATH with .dat); throws std::runtime_error
// naming the command when gnuplot is missing or fails.
void draw_png(const Chart& chart, const std::string& png_path);

}  // namespace suffusion::cli
