// `sptune model [REQUEST] [--scenario FILE]`: the model's quantities at one
// state, for checking the model from outside. REQUEST (file or stdin) is
// {"pose":[6], "rate":[6], "forces":[6]}; rate and forces default to zeros.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"

namespace sptune::cli {
namespace {

struct ModelRequest {
  Vec6 pose = Vec6::Zero();
  Vec6 rate = Vec6::Zero();
  Vec6 forces = Vec6::Zero();

  template <class V>
  void visit_fields(V& v) {
    v.field("pose", pose, {.description = "[x y z alpha beta gamma]", .unit = "m, rad"});
    v.field("rate", rate, {.description = "Euler-rate generalised velocity", .unit = "m/s, rad/s", .required = false});
    v.field("forces", forces, {.description = "leg forces, positive extending", .unit = "N", .required = false});
  }
};

nlohmann::json matrix_json(const Mat6& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) rows.push_back(save_value(Vec6(m.row(i).transpose())));
  return rows;
}

void run_model(const std::string& request_path, const std::string& scenario_path) {
  const ScenarioSpec s = load_scenario_or_default(scenario_path);
  const Platform platform = Platform::from_spec(s.platform, s.payload);
  std::string source;
  const nlohmann::json doc = read_json_input(request_path, source);
  const auto req = load_from_json<ModelRequest>(doc, JsonPath{source, ""});

  LegKinematics k;
  if (!compute_leg_kinematics(platform, req.pose, k))
    throw InputError(JsonPath{source, "/pose"}.where(), "pose is not reachable: a leg has zero length");
  const double cond = jacobian_condition(k.jacobian);
  if (!(cond < 1e12))
    throw InputError(JsonPath{source, "/pose"}.where(), "pose is singular: condition number of J exceeds 1e12");

  nlohmann::json out;
  out["pose"] = save_value(req.pose);
  out["q"] = save_value(k.lengths);
  out["J"] = matrix_json(k.jacobian);
  out["leg_rates"] = save_value(Vec6(leg_rates(k, req.rate)));
  out["jacobian_condition"] = cond;
  out["in_workspace"] = platform.workspace().contains(req.pose);
  print_json(out);
}

}  // namespace

void add_model_command(CLI::App& app, GlobalOptions&) {
  auto* cmd = app.add_subcommand("model", "print q, J and leg rates for a pose and rate given as JSON");
  auto request = std::make_shared<std::string>();
  auto scenario = std::make_shared<std::string>();
  cmd->add_option("request", *request, "JSON {\"pose\":[6], \"rate\":[6], \"forces\":[6]} (default: stdin)");
  cmd->add_option("-s,--scenario", *scenario, "scenario JSON (default: the embedded thesis platform)");
  cmd->callback([request, scenario] { run_model(*request, *scenario); });
}

}  // namespace sptune::cli
