// `suffusion keys [KIND]`: the documented keys of each scene kind, from the schema itself.
#include <iostream>

#include "commands.hpp"
#include "suffusion/common/config.hpp"
#include "suffusion/common/config_docs.hpp"
#include "suffusion/training/scene_kinds.hpp"

namespace suffusion::cli {

void add_keys(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("keys", "list the keys of a scene kind: unit, default, range");
  auto kind = std::make_shared<std::string>();
  command->add_option("kind", *kind, "scene kind (default: all)");
  command->footer("Example: suffusion keys element");
  command->callback([kind, &exit_code] {
    bool found = false;
    for (const config::SceneSchema* schema : training::scene_kinds().schemas()) {
      if (!kind->empty() && schema->kind != *kind) continue;
      std::cout << config::markdown_key_table(*schema);
      found = true;
    }
    if (!found) {
      std::string kinds;
      for (const config::SceneSchema* schema : training::scene_kinds().schemas()) kinds += " " + schema->kind;
      throw BadInput("unknown scene kind '" + *kind + "'; accepted:" + kinds);
    }
    exit_code = exit_ok;
  });
}

}  // namespace suffusion::cli
