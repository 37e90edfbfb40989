// `suffusion export RUN.h5 --series|--summary [-o FILE]`: CSV for spreadsheets.
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "open_run.hpp"
#include "suffusion/common/series_csv.hpp"

namespace suffusion::cli {

namespace {
struct ExportOptions {
  std::string run_file;
  std::string output;  // empty: stdout
  bool series = false;
  bool summary = false;
};
}  // namespace

void add_export(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* command = app.add_subcommand("export", "write the series or summary of a run file as CSV");
  auto options = std::make_shared<ExportOptions>();
  command->add_option("run", options->run_file, "run file (HDF5)")->required();
  auto* series = command->add_flag("--series", options->series, "all /series, one row per time");
  auto* summary = command->add_flag("--summary", options->summary, "the /summary scalars");
  series->excludes(summary);
  command->add_option("-o,--output", options->output, "CSV file to write (default: stdout)");
  command->footer("Example: suffusion export runs/GS-C-5.h5 --series -o GS-C-5.csv");
  command->callback([options, &global, &exit_code] {
    if (!options->series && !options->summary) {
      throw BadInput("export: choose --series or --summary");
    }
    const RunReader run = open_run(options->run_file);
    std::ofstream file;
    if (!options->output.empty()) {
      file.open(options->output);
      if (!file) throw BadInput("export: cannot write " + options->output);
    }
    std::ostream& out = options->output.empty() ? std::cout : file;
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
