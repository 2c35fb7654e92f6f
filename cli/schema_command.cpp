// `sptune schema`: print the scenario JSON Schema generated from the field
// lists (the file in scenarios/schema/ is this output, checked by a test).
#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::cli {

void add_schema_command(CLI::App& app, GlobalOptions&) {
  auto* cmd = app.add_subcommand("schema", "print the JSON Schema of the scenario format");
  cmd->callback([] { print_json(scenario_schema()); });
}

}  // namespace sptune::cli
