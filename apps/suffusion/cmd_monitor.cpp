// `suffusion monitor MONITOR.toml`: reads a dam's sensor readings, assimilates them and raises
// alarms (monitor_run.hpp); JSON lines on standard output, the log in HDF5.
#include <csignal>
#include <iostream>

#include "commands.hpp"
#include "suffusion/monitor/line_source.hpp"
#include "suffusion/monitor/monitor_run.hpp"
#include "suffusion/training/scene_files.hpp"

namespace suffusion::cli {

namespace {

extern "C" void stop_on_signal(int) { monitor::LineSource::request_stop(); }

}  // namespace

void add_monitor(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto* command = app.add_subcommand("monitor", "assimilate a dam's sensor readings and raise alarms (JSON lines out)");
  auto file = std::make_shared<std::string>();
  auto options = std::make_shared<monitor::MonitorRunOptions>();
  auto log = std::make_shared<std::string>();
  command->add_option("monitor", *file, "monitor file (TOML, kind = \"monitor\")")->required();
  command->add_flag("--resume", options->resume, "go on from the log of a stopped or killed monitor");
  command->add_flag("--overwrite", options->overwrite, "replace an existing log");
  command->add_option("--log", *log, "the HDF5 log (default: the file's output.log, or runs/monitor/<name>.h5)");
  command->footer("Example: suffusion monitor configs/scenes/monitor/dam-twin.toml --overwrite");
  command->callback([file, options, log, &global, &exit_code] {
    check_run_file_option("monitor", *log);
    monitor::MonitorConfig config = monitor::make_monitor_config(training::load_kind(*file, "monitor"));
    if (!log->empty()) config.log_file = *log;
    std::signal(SIGINT, stop_on_signal);
    std::signal(SIGTERM, stop_on_signal);
    const monitor::MonitorSummary s = monitor::run_monitor(config, *options, std::cout);
    if (!global.quiet) {
      std::cerr << "monitor: " << s.lines << " lines, " << s.taken << " readings taken, " << s.replayed
                << " replayed from the log, " << s.already_taken << " already taken, " << s.refused_lines
                << " refused, " << s.refused_values << " values left out, " << s.alarm_events << " alarm events; log "
                << config.log_file << '\n';
    }
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
