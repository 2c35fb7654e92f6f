// `sptune validate FILE`: every check the commands run on a scenario before
// they simulate (optim/scenario_check.hpp); exit 2 with the first problem
// (file, JSON path, allowed range) when it is not valid.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::cli {

void add_validate_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("validate", "check a scenario file as every command would before running it");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path, "scenario JSON")->required();
  cmd->callback([path, &global] {
    const ScenarioSpec s = load_scenario_file(*path);
    const ScenarioCheck check = check_scenario_input(s, *path, global.quiet);
    if (global.quiet) return;
    std::cout << *path << ": valid scenario \"" << s.name << "\" (";
    for (std::size_t i = 0; i < check.checked.size(); ++i) std::cout << (i ? "; " : "") << check.checked[i];
    std::cout << ")\n";
  });
}

}  // namespace sptune::cli
