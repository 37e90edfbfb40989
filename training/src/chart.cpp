#include "suffusion/training/chart.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace suffusion::training {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs gnuplot on the script; removes script and data after success.
void run_gnuplot(const std::string& script_path, const std::string& data_path) {
  const std::string command = "gnuplot " + quoted(script_path) + " 2>&1";
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("gnuplot is not installed (scripts/install-deps.sh installs "
                             "gnuplot-nox); the data is in " + data_path);
  }
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("'" + command + "' failed; the data is in " + data_path);
  }
  std::filesystem::remove(data_path);  // the caller keeps the data as CSV
  std::filesystem::remove(script_path);
}

}  // namespace

void draw_field_png(const FieldMap& map, const std::string& png_path) {
  const std::string stem = png_path.substr(0, png_path.rfind('.'));
  const std::string data_path = stem + ".dat", script_path = stem + ".gp";
  {
    std::ofstream data(data_path);
    if (!data) throw std::runtime_error("cannot write " + data_path);
    data.precision(10);
    for (std::size_t k = 0; k < map.x.size(); ++k) data << map.x[k] << ' ' << map.y[k] << ' ' << map.value[k] << '\n';
  }
  {
    std::ofstream gp(script_path);
    gp << "set terminal png size 1200,500 font ',11'\n"
       << "set output " << quoted(png_path) << '\n'
       << "set title " << quoted(map.title) << " noenhanced\n"
       << "set xlabel " << quoted(map.x_label) << "\nset ylabel " << quoted(map.y_label) << '\n'
       << "set cblabel " << quoted(map.value_label) << " noenhanced\nset size ratio -1\nset palette rgb 33,13,10\n"
       << "plot " << quoted(data_path) << " using 1:2:3 with points pt 5 ps 0.8 palette notitle\n";
  }
  run_gnuplot(script_path, data_path);
}

void draw_png(const Chart& chart, const std::string& png_path) {
  const std::string data_path = png_path.substr(0, png_path.rfind('.')) + ".dat";
  {
    std::ofstream data(data_path);
    if (!data) throw std::runtime_error("cannot write " + data_path);
    data.precision(17);
    for (const ChartSeries& s : chart.series) {  // one gnuplot data block per series
      data << "# " << s.title << '\n';
      for (std::size_t k = 0; k < s.x.size(); ++k) data << s.x[k] << ' ' << s.y[k] << '\n';
      data << "\n\n";
    }
  }
  const std::string script_path = png_path.substr(0, png_path.rfind('.')) + ".gp";
  {
    std::ofstream gp(script_path);
    gp << "set terminal png size 900,600 font ',11'\n"
       << "set output " << quoted(png_path) << '\n'
       << "set title " << quoted(chart.title) << " noenhanced\n"
       << "set xlabel " << quoted(chart.x_label) << '\n'
       << "set ylabel " << quoted(chart.y_label) << '\n'
       << "set grid\nset key " << chart.key_position << '\n';
    if (chart.log_x) gp << "set logscale x\nset format x '10^{%L}'\n";
    if (chart.log_y) gp << "set logscale y\nset format y '10^{%L}'\n";
    gp << "plot ";
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
      const bool dense = chart.series[k].x.size() > 30;
      const char* style = chart.series[k].points ? (dense ? "points pt 7 ps 0.5" : "points pt 7 ps 1.5")
                          : dense                    ? "lines"  // dense: no marks
                                                          : "linespoints";
      gp << (k ? ", " : "") << quoted(data_path) << " index " << k << " with " << style;
      if (chart.series[k].colour > 0) gp << " lt " << chart.series[k].colour;
      gp << " lw 2 title " << quoted(chart.series[k].title) << " noenhanced";  // titles as written
    }
    gp << '\n';
  }
  run_gnuplot(script_path, data_path);
}

}  // namespace suffusion::training
