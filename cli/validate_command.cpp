// `sptune validate FILE`: load and check a scenario; exit 2 with the first
// problem (file, JSON path, allowed range) when it is not valid.
#include <iostream>

#include "cli/commands.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::cli {

void add_validate_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("validate", "check a scenario file");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path, "scenario JSON")->required();
  cmd->callback([path, &global] {
    const ScenarioSpec s = load_scenario_file(*path);
    (void)Platform::from_spec(s.platform, s.payload);  // the model builds from it
    if (!global.quiet) std::cout << *path << ": valid scenario \"" << s.name << "\"\n";
  });
}

}  // namespace sptune::cli
