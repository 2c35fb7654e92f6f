#include "cli/fk_request.hpp"

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/forward_kinematics.hpp"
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
    // A residual of a centimetre is no longer a pose; a larger "tolerance" would accept the start itself.
    v.field("tolerance", tolerance,
            {.description = "max leg-length residual", .unit = "m", .bounds = Bounds{0.0, 1e-2, true, false},
             .required = false});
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

}  // namespace

FkAnswer solve_fk_request(const Platform& platform, const nlohmann::json& doc, const std::string& source,
                          std::string_view method_name, const FkNetwork* net_ptr, const std::string& net_source) {
  const auto req = load_from_json<FkRequest>(doc, JsonPath{source, ""});
  FkOptions opt;
  opt.max_iterations = req.max_iterations;
  opt.tolerance = req.tolerance;
  // Lengths the actuators cannot take have no pose to find.
  if (const auto& stroke = platform.legs().stroke)
    if (const int leg = stroke->first_outside(req.lengths); leg >= 0)
      throw InputError(source + ": /lengths/" + std::to_string(leg),
                       "outside the platform's stroke: " + stroke->describe_outside(leg, req.lengths(leg)));
  LegKinematics scratch;
  nlohmann::json out;
  out["method"] = std::string(method_name);
  FkResult r;
  if (method_name == "nr") {
    if (net_ptr) throw InputError("--net", "only --method nn or hybrid uses a network");
    r = solve_forward_kinematics(platform, req.lengths, req.start.value_or(platform.home_pose()), opt, scratch);
  } else {
    if (!net_ptr)
      throw InputError("--net", "--method " + std::string(method_name) + " needs a trained network (sptune fk-train)");
    if (req.start) throw InputError(source + ": /start", "a start pose is for --method nr; the network gives the start");
    const FkNetwork& net = *net_ptr;
    MlpWorkspace ws(net.mlp());
    const FkMethod method = method_name == "nn" ? FkMethod::network : FkMethod::hybrid;
    const NetworkFkResult nr = network_forward_kinematics(platform, net, method, req.lengths, opt, scratch, ws);
    if (nr.leg_out_of_range >= 0) {
      const int i = nr.leg_out_of_range;
      throw InputError(source + ": /lengths/" + std::to_string(i),
                       "leg " + std::to_string(i + 1) + " = " + std::to_string(req.lengths(i)) +
                           " m is outside the training range of " + net_source + ": [" +
                           std::to_string(net.legs_lower()(i)) + ", " + std::to_string(net.legs_upper()(i)) +
                           "] m; use --method nr");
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
  return {std::move(out), r.ok()};
}

}  // namespace sptune::cli
