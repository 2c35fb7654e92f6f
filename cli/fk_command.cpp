// `sptune fk [REQUEST] [--scenario FILE] [--method nr|nn|hybrid] [--net FILE]`:
// leg lengths -> pose by damped Newton-Raphson (nr, from "start", default the
// home pose), by a trained network (nn), or by Newton-Raphson from the
// network's estimate (hybrid; no start needed). REQUEST is
// {"lengths":[6], "start":[6]}. Prints converged, status, iterations, residual and, when
// converged, the pose. Otherwise there is no "pose" (a reader must not take
// the start pose of a stalled solve for an answer): "last_iterate" and a
// message instead, and exit 1.
#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/forward_kinematics.hpp"
#include "lib/model/platform.hpp"
#include "lib/nn/network_forward_kinematics.hpp"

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

struct FkArgs {
  std::string request;
  std::string scenario;
  std::string method = "nr";
  std::string net;
};

void run_fk(const FkArgs& a, GlobalOptions& global) {
  const ScenarioSpec s = load_scenario_input(a.scenario, "platform").spec;
  const Platform platform = Platform::from_spec(s.platform, s.payload);
  std::string source;
  const nlohmann::json doc = read_json_input(a.request, source);
  const auto req = load_from_json<FkRequest>(doc, JsonPath{source, ""});
  FkOptions opt;
  opt.max_iterations = req.max_iterations;
  opt.tolerance = req.tolerance;
  LegKinematics scratch;
  nlohmann::json out;
  out["method"] = a.method;
  FkResult r;
  if (a.method == "nr") {
    if (!a.net.empty()) throw InputError("--net", "only --method nn or hybrid uses a network");
    r = solve_forward_kinematics(platform, req.lengths, req.start.value_or(platform.home_pose()), opt, scratch);
  } else {
    if (a.net.empty()) throw InputError("--net", "--method " + a.method + " needs a trained network (sptune fk-train)");
    if (req.start) throw InputError(source + ": /start", "a start pose is for --method nr; the network gives the start");
    const FkNetwork net = load_fk_network_file(a.net);
    net.check_platform(platform, a.net);
    MlpWorkspace ws(net.mlp());
    const FkMethod method = a.method == "nn" ? FkMethod::network : FkMethod::hybrid;
    const NetworkFkResult nr = network_forward_kinematics(platform, net, method, req.lengths, opt, scratch, ws);
    if (nr.leg_out_of_range >= 0) {
      const int i = nr.leg_out_of_range;
      throw InputError(source + ": /lengths/" + std::to_string(i),
                       "leg " + std::to_string(i + 1) + " = " + std::to_string(req.lengths(i)) +
                           " m is outside the network's training range [" + std::to_string(net.legs_lower()(i)) +
                           ", " + std::to_string(net.legs_upper()(i)) + "] m; use --method nr");
    }
    r = nr.fk;
    if (method == FkMethod::hybrid) out["network_pose"] = save_value(nr.network_pose);
    if (method == FkMethod::network) r.residual = (leg_lengths(platform, r.pose) - req.lengths).cwiseAbs().maxCoeff();
  }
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
  auto a = std::make_shared<FkArgs>();
  cmd->add_option("request", a->request, "JSON {\"lengths\":[6], \"start\":[6]} (default: stdin)");
  cmd->add_option("-s,--scenario", a->scenario, "scenario JSON (default: the embedded thesis platform)");
  cmd->add_option("--method", a->method, "nr (Newton-Raphson) | nn (network) | hybrid (network, then Newton-Raphson)")
      ->check(CLI::IsMember({"nr", "nn", "hybrid"}));
  cmd->add_option("--net", a->net, "trained network file (sptune fk-train) for nn and hybrid");
  cmd->callback([a, &global] { run_fk(*a, global); });
}

}  // namespace sptune::cli
