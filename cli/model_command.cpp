// `sptune model [REQUEST] [--scenario FILE]`: the model's quantities at one
// state, for checking the model from outside. REQUEST (file or stdin) is
// {"pose":[6], "rate":[6], "forces":[6], "payload":{...}}; rate and forces
// default to zeros, payload to the scenario's. acc is Xdd for the given leg
// forces without friction or disturbance; static_forces solve J^T f = G.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/model_request.hpp"

namespace sptune::cli {
namespace {

void run_model(const std::string& request_path, const std::string& scenario_path) {
  const ScenarioSpec s = load_scenario_input(scenario_path, "platform").spec;
  std::string source;
  const nlohmann::json doc = read_json_input(request_path, source);
  print_json(evaluate_model_request(s, doc, source));
}

}  // namespace

void add_model_command(CLI::App& app, GlobalOptions&) {
  auto* cmd = app.add_subcommand("model", "print q, J, leg rates, M, Cv, G, acc and static forces for a state given as JSON");
  auto request = std::make_shared<std::string>();
  auto scenario = std::make_shared<std::string>();
  cmd->add_option("request", *request, "JSON {\"pose\":[6], \"rate\":[6], \"forces\":[6]} (default: stdin)");
  cmd->add_option("-s,--scenario", *scenario, "scenario JSON (default: the embedded thesis platform)");
  cmd->callback([request, scenario] { run_model(*request, *scenario); });
}

}  // namespace sptune::cli
