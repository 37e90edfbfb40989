// suffusion: predicts internal erosion (suffusion) of gap-graded soils.
// See README.md for the subcommands; `suffusion SUBCOMMAND --help` shows each with an example.
#include <iostream>

#include "commands.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/git_describe.hpp"

int main(int argc, char** argv) {
  using namespace suffusion::cli;
  CLI::App app{"suffusion: prediction of internal erosion (suffusion) in gap-graded soils"};
  app.set_version_flag("--version",
                       std::string("suffusion " SUFFUSION_VERSION " (") + SUFFUSION_GIT_DESCRIBE + ")");
  app.require_subcommand(1);
  app.fallthrough();
  app.footer("Exit codes: 0 ok, 1 run failed, 2 bad input.\n"
             "Example: suffusion predict configs/default.toml");

  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "no progress output on stderr");

  int exit_code = exit_ok;
  add_predict(app, exit_code);
  add_check(app, exit_code);
  add_keys(app, exit_code);
  add_info(app, exit_code);
  add_export(app, global, exit_code);
  add_report(app, exit_code);
  add_dem(app, global, exit_code);
  add_fem(app, global, exit_code);
  add_train(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);  // prints help, version or the parse error
    return code == 0 ? exit_ok : exit_bad_input;
  } catch (const suffusion::config::ConfigError& error) {
    std::cerr << error.what() << '\n';
    return exit_bad_input;
  } catch (const suffusion::BadInput& error) {
    std::cerr << "suffusion: " << error.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& error) {
    std::cerr << "suffusion: error: " << error.what() << '\n';
    return exit_run_failed;
  }
  return exit_code;
}
