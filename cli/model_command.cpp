// `sptune model [REQUEST] [--scenario FILE]`: the model's quantities at one
// state, for checking the model from outside. REQUEST (file or stdin) is
// {"pose":[6], "rate":[6], "forces":[6], "payload":{...}}; rate and forces
// default to zeros, payload to the scenario's. acc is Xdd for the given leg
// forces without friction or disturbance; static_forces solve J^T f = G.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/platform_dynamics.hpp"
#include "lib/model/platform.hpp"

namespace sptune::cli {
namespace {

struct ModelRequest {
  Vec6 pose = Vec6::Zero();
  Vec6 rate = Vec6::Zero();
  Vec6 forces = Vec6::Zero();
  std::optional<RigidBodySpec> payload;  // replaces the scenario's payload when given

  template <class V>
  void visit_fields(V& v) {
    v.field("pose", pose, {.description = "[x y z alpha beta gamma]", .unit = "m, rad"});
    v.field("rate", rate, {.description = "Euler-rate generalised velocity", .unit = "m/s, rad/s", .required = false});
    v.field("forces", forces, {.description = "leg forces, positive extending", .unit = "N", .required = false});
    v.field("payload", payload,
            {.description = "payload fixed to the platform: mass, com (platform frame), inertia about its CG"});
  }
};

nlohmann::json matrix_json(const Mat6& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) rows.push_back(save_value(Vec6(m.row(i).transpose())));
  return rows;
}

void run_model(const std::string& request_path, const std::string& scenario_path) {
  const ScenarioSpec s = load_scenario_input(scenario_path, "platform").spec;
  std::string source;
  const nlohmann::json doc = read_json_input(request_path, source);
  const auto req = load_from_json<ModelRequest>(doc, JsonPath{source, ""});
  const Platform platform = Platform::from_spec(s.platform, req.payload ? req.payload : s.payload);

  DynamicsData d;
  const DynamicsStatus status = compute_dynamics(platform, req.pose, req.rate, d);
  if (status == DynamicsStatus::degenerate_leg)
    throw InputError(JsonPath{source, "/pose"}.where(), "pose is not reachable: a leg has zero length");
  const double cond = jacobian_condition(d.kin.jacobian);
  if (!(cond < 1e12))
    throw InputError(JsonPath{source, "/pose"}.where(),
                     "pose is singular: condition number of J is above 1e12, leg forces are undefined");
  if (status != DynamicsStatus::ok)
    throw InputError(JsonPath{source, ""}.where(), "model evaluation failed: " + std::string(to_string(status)));
  Vec6 acc, static_forces;
  forward_dynamics(platform, req.pose, req.rate, req.forces, d, acc);
  static_leg_forces(d, static_forces);

  nlohmann::json out;
  out["pose"] = save_value(req.pose);
  out["rate"] = save_value(req.rate);
  out["forces"] = save_value(req.forces);
  out["q"] = save_value(d.kin.lengths);
  out["J"] = matrix_json(d.kin.jacobian);
  out["leg_rates"] = save_value(d.leg_rates);
  out["jacobian_condition"] = cond;
  out["in_workspace"] = platform.workspace().contains(req.pose);
  out["M"] = matrix_json(d.mass);
  out["Cv"] = save_value(d.coriolis);
  out["G"] = save_value(d.gravity);
  out["acc"] = save_value(acc);
  out["static_forces"] = save_value(static_forces);
  out["moving_mass"] = platform.moving_body().mass;
  print_json(out);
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
