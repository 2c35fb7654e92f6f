#include "cli/model_request.hpp"

#include "lib/config/input_error.hpp"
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

}  // namespace

nlohmann::json evaluate_model_request(const ScenarioSpec& s, const nlohmann::json& doc, const std::string& source) {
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
  // Finite inputs can still overflow (forces of 1e308 N): an answer of nulls is no answer.
  if (!acc.allFinite() || !static_forces.allFinite() || !d.mass.allFinite())
    throw InputError(JsonPath{source, ""}.where(),
                     "model evaluation failed: the result is not finite (forces, rates or pose too large)");

  nlohmann::json out;
  out["pose"] = save_value(req.pose);
  out["rate"] = save_value(req.rate);
  out["forces"] = save_value(req.forces);
  out["q"] = save_value(d.kin.lengths);
  out["J"] = matrix_json(d.kin.jacobian);
  out["leg_rates"] = save_value(d.leg_rates);
  out["jacobian_condition"] = cond;
  out["in_workspace"] = platform.workspace().contains(req.pose);
  if (const auto& stroke = platform.legs().stroke) {  // IK: the legs this pose needs, against their travel
    const int leg = stroke->first_outside(d.kin.lengths);
    out["in_stroke"] = leg < 0;
    if (leg >= 0) out["stroke_violation"] = stroke->describe_outside(leg, d.kin.lengths(leg));
  }
  out["M"] = matrix_json(d.mass);
  out["Cv"] = save_value(d.coriolis);
  out["G"] = save_value(d.gravity);
  out["acc"] = save_value(acc);
  out["static_forces"] = save_value(static_forces);
  out["moving_mass"] = platform.moving_body().mass;
  return out;
}

}  // namespace sptune::cli
