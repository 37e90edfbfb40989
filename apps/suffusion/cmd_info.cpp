// `suffusion info RUN.h5`: provenance, series and summary of a run file.
#include <iostream>

#include "commands.hpp"
#include "open_run.hpp"
#include "suffusion/common/format.hpp"

namespace suffusion::cli {

void add_info(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("info", "show the provenance, series and summary of a run file");
  auto file = std::make_shared<std::string>();
  command->add_option("run", *file, "run file (HDF5)")->required();
  command->footer("Example: suffusion info runs/GS-C-5.h5");
  command->callback([file, &exit_code] {
    const RunReader run = open_run(*file);
    for (const char* name : {"solver", "solver_version", "git_describe", "scene", "created_utc"}) {
      std::cout << name << ": " << run.text_attribute(name) << '\n';
    }
    std::cout << "seed: " << run.integer_attribute("seed")
              << "\nthreads: " << run.integer_attribute("threads")
              << "\nwall_seconds: " << format_number(run.real_attribute("wall_seconds")) << '\n';
    std::cout << "series:\n";
    for (const std::string& name : run.series_names()) {
      const SeriesData data = run.series(name);
      std::cout << "  " << name << " [" << data.units << "] " << data.values.size() << " rows: "
                << data.description << '\n';
    }
    std::cout << "summary:\n";
    for (const SummaryValue& entry : run.summary()) {
      std::cout << "  " << entry.name << " = " << format_number(entry.value) << " " << entry.units
                << ": " << entry.description << '\n';
    }
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
