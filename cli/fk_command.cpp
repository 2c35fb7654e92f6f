// `sptune fk [REQUEST] [--scenario FILE]`: leg lengths -> pose by damped
// Newton-Raphson. REQUEST is {"lengths":[6], "start":[6]} (start defaults to
// the home pose). Prints converged, status, iterations, residual and, when
// converged, the pose. Otherwise there is no "pose" (a reader must not take
// the start pose of a stalled solve for an answer): "last_iterate" and a
// message instead, and exit 1.
#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/forward_kinematics.hpp"
#include "lib/model/platform.hpp"

namespace sptune::cli {
namespace {

struct FkRequest {
  Vec6 lengths = Vec6::Zero();
  std::optional<Vec6> start;
  int max_iterations = FkOptions{}.max_iterations;
  double tolerance = FkOptions{}.tolerance;

  template <class V>
  void visit_fields(V& v) {
    v.field("lengths", lengths, {.description = "measured leg lengths", .unit = "m", .bounds = Bounds::positive()});
    v.field("start", start, {.description = "initial guess (default: home pose)", .unit = "m, rad"});
    v.field("max_iterations", max_iterations, {.bounds = Bounds::closed(1, 10000), .required = false});
    v.field("tolerance", tolerance,
            {.description = "max leg-length residual", .unit = "m", .bounds = Bounds::positive(), .required = false});
  }
};

std::string not_converged_message(FkStatus s) {
  switch (s) {
    case FkStatus::max_iterations: return "no pose: the residual was still above the tolerance after max_iterations";
    case FkStatus::stalled: return "no pose: no step reduced the residual (unreachable lengths, or try another start)";
    case FkStatus::implausible:
      return "no pose: the lengths are met only outside the plausible box (another assembly mode)";
    case FkStatus::degenerate: return "no pose: degenerate geometry (a zero-length leg)";
    case FkStatus::converged: break;
  }
  return "no pose";
}

void run_fk(const std::string& request_path, const std::string& scenario_path, GlobalOptions& global) {
  const ScenarioSpec s = load_scenario_input(scenario_path, "platform").spec;
  const Platform platform = Platform::from_spec(s.platform, s.payload);
  std::string source;
  const nlohmann::json doc = read_json_input(request_path, source);
  const auto req = load_from_json<FkRequest>(doc, JsonPath{source, ""});
  FkOptions opt;
  opt.max_iterations = req.max_iterations;
  opt.tolerance = req.tolerance;
  LegKinematics scratch;
  const FkResult r = solve_forward_kinematics(platform, req.lengths, req.start.value_or(platform.home_pose()), opt,
                                              scratch);
  nlohmann::json out;
  out["converged"] = r.ok();
  out["status"] = std::string(to_string(r.status));
  if (r.ok()) {
    out["pose"] = save_value(r.pose);
    out["in_workspace"] = platform.workspace().contains(r.pose);
  } else {
    out["message"] = not_converged_message(r.status);
    out["last_iterate"] = save_value(r.pose);
  }
  out["iterations"] = r.iterations;
  out["residual"] = r.residual;
  print_json(out);
  if (!r.ok()) global.exit_status = 1;
}

}  // namespace

void add_fk_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("fk", "forward kinematics: leg lengths (JSON) -> pose");
  auto request = std::make_shared<std::string>();
  auto scenario = std::make_shared<std::string>();
  cmd->add_option("request", *request, "JSON {\"lengths\":[6], \"start\":[6]} (default: stdin)");
  cmd->add_option("-s,--scenario", *scenario, "scenario JSON (default: the embedded thesis platform)");
  cmd->callback([request, scenario, &global] { run_fk(*request, *scenario, global); });
}

}  // namespace sptune::cli
