// `suffusion check SCENE...`: validates scene files and reports every problem in each.
#include <iostream>

#include "commands.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/common/format.hpp"
#include "suffusion/training/run_inputs.hpp"
#include "suffusion/training/scene_kinds.hpp"

namespace suffusion::cli {

void add_check(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("check", "validate scene files without running them");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("scenes", *files, "scene files (TOML)")->required();
  command->footer("Example: suffusion check configs/default.toml configs/scenes/element/*.toml");
  command->callback([files, &exit_code] {
    exit_code = exit_ok;
    for (const std::string& file : *files) {
      try {
        const config::SceneTable table = config::load_scene(file, training::scene_kinds());
        training::check_run_inputs(table);
        std::cout << "ok      " << printable(file) << "  (" << table.schema().kind << " \""
                  << printable(table.text("name")) << "\")\n";
      } catch (const config::ConfigError& error) {
        std::cout << "invalid " << printable(file) << '\n';
        std::cerr << error.what() << '\n';  // escaped: Diagnostic::format
        exit_code = exit_bad_input;
      } catch (const BadInput& error) {
        std::cout << "invalid " << printable(file) << '\n';
        std::cerr << printable(file) << ": " << printable(error.what()) << '\n';
        exit_code = exit_bad_input;
      }
    }
  });
}

}  // namespace suffusion::cli
