// `suffusion export RUN.h5 --series|--summary [-o FILE]`: CSV for spreadsheets; `suffusion export
// PARAMS.toml --c-header [-o FILE.h]`: a dam parameter file as C initialisers (dam_params_c_header.hpp).
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "open_run.hpp"
#include "suffusion/common/series_csv.hpp"
#include "suffusion/element_files/dam_params_c_header.hpp"

namespace suffusion::cli {

namespace {
struct ExportOptions {
  std::string file;    // a run file, or a dam_params file with --c-header
  std::string output;  // empty: stdout
  bool series = false;
  bool summary = false;
  bool c_header = false;
};

// `path`, or stdout when it is empty; opened once the input has been read, so that a refused
// input leaves no empty file.
std::ostream& output(const std::string& path, std::ofstream& file) {
  if (path.empty()) return std::cout;
  file.open(path);
  if (!file) throw BadInput("export: cannot write " + path);
  return file;
}
}  // namespace

void add_export(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* command = app.add_subcommand(
      "export", "write the series or summary of a run file as CSV, or a dam parameter file as a C header");
  auto options = std::make_shared<ExportOptions>();
  command->add_option("file", options->file, "run file (HDF5), or with --c-header a dam_params file (TOML)")
      ->required();
  auto* series = command->add_flag("--series", options->series, "all /series, one row per time");
  auto* summary = command->add_flag("--summary", options->summary, "the /summary scalars");
  auto* c_header = command->add_flag("--c-header", options->c_header,
                                     "the dam_params file as static const suffusion_dam_params and "
                                     "suffusion_dam_settings initialisers (suffusion/dam.h)");
  series->excludes(summary);
  c_header->excludes(series)->excludes(summary);
  command->add_option("-o,--output", options->output, "file to write (default: stdout)");
  command->footer("Example: suffusion export runs/GS-C-5.h5 --series -o GS-C-5.csv\n"
                  "         suffusion export configs/params/dam-coarse.toml --c-header -o dam_params.h");
  command->callback([options, &global, &exit_code] {
    if (!options->series && !options->summary && !options->c_header) {
      throw BadInput("export: choose --series, --summary or --c-header");
    }
    std::ofstream file;
    if (options->c_header) {
      const std::string header = dam_params_c_header(read_dam_params_file(options->file));
      std::ostream& out = output(options->output, file);
      out << header;
      out.flush();
      if (!out) throw std::runtime_error("export: writing the C header failed");
      exit_code = exit_ok;
      return;
    }
    const RunReader run = open_run(options->file);
    std::ostream& out = output(options->output, file);
    if (options->summary) {
      write_summary_csv(run, out);
    } else {
      const double rows = static_cast<double>(run.series("t").values.size());
      Progress progress("export", rows, "rows", progress_style_for_stderr(global.quiet), std::cerr);
      write_series_csv(run, out, &progress);
    }
    out.flush();
    if (!out) throw std::runtime_error("export: writing the CSV failed");
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
