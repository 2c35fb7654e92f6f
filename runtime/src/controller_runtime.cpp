#include "runtime/src/controller_runtime.hpp"
#include "runtime/src/c_enum_value.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/control/joint_reference.hpp"
#include "lib/scenario/embedded_scenarios.hpp"
#include "lib/scenario/gains_file.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::runtime {
namespace {

nlohmann::json parse(const std::string& text, const std::string& source) {
  try {
    return parse_json_text(text, source);
  } catch (const InputError& e) {
    throw OpenError(SPTUNE_ERROR_PARSE, e.what());
  }
}

// An unknown controller type gets its own code, before anything loads it.
void check_controller_type(const nlohmann::json& spec, const JsonPath& at) {
  if (!spec.is_object() || !spec.contains("type") || !spec["type"].is_string()) return;  // the loader says what is wrong
  const std::string type = spec["type"].get<std::string>();
  const std::vector<std::string> known = controller_types();
  if (std::find(known.begin(), known.end(), type) == known.end())
    throw OpenError(SPTUNE_ERROR_UNKNOWN_CONTROLLER,
                    at.key("type").where() + ": " + unknown_name_message("controller type", type, known));
}

// The embedded scenario whose name a gains file records.
ScenarioSpec embedded_scenario_named(const std::string& name, std::string& source) {
  for (const std::string& key : embedded_scenario_names()) {
    if (key.ends_with(".fis") || key.ends_with(".fll")) continue;  // fuzzy systems, not scenarios
    const nlohmann::json doc = nlohmann::json::parse(embedded_scenario_text(key), nullptr, false);
    // Controller presets and networks are built in too: only scenarios have cases.
    if (!doc.is_object() || !doc.contains("cases") || doc.value("name", "") != name) continue;
    source = embedded_scenario_source(key);
    return load_scenario(doc, source);
  }
  throw OpenError(SPTUNE_ERROR_ARGUMENT, "the gains were designed on scenario \"" + name +
                                              "\", which is not one of the scenarios built into sptune: pass "
                                              "its text as scenario_json");
}

bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

Vec6 vec6(const double* v) { return Eigen::Map<const Vec6>(v); }

// The largest computation delay a design covered: the case's own, or the
// largest its uncertainty draws (a robust design over delays).
int covered_computation_delay(const ScenarioSpec& spec, int case_delay) {
  int delay = case_delay;
  if (!spec.uncertainty || !spec.uncertainty->is_object()) return delay;
  const nlohmann::json& u = *spec.uncertainty;
  if (!u.contains("parameters") || !u["parameters"].is_object() || !u["parameters"].contains("computation_delay"))
    return delay;
  const nlohmann::json& d = u["parameters"]["computation_delay"];
  if (d.contains("values") && d["values"].is_array())
    for (const auto& v : d["values"])
      if (v.is_number()) delay = std::max(delay, static_cast<int>(v.get<double>()));
  if (d.contains("max") && d["max"].is_number()) delay = std::max(delay, static_cast<int>(d["max"].get<double>()));
  return delay;
}

}  // namespace

ControllerRuntime::ControllerRuntime(const OpenRequest& r) {
  if (!r.gains_json && !r.scenario_json)
    throw OpenError(SPTUNE_ERROR_ARGUMENT, "neither gains_json nor scenario_json: nothing names a controller");
  const std::string gains_source = r.gains_path.value_or("<gains>");
  std::string scenario_source = r.scenario_path.value_or("<scenario>");
  try {
    ControllerSpec controller;
    JsonPath at;
    std::optional<GainsFile> gains;
    if (r.gains_json) {
      const nlohmann::json doc = parse(*r.gains_json, gains_source);
      const bool is_gains = is_gains_document(doc);
      check_controller_type(is_gains ? doc["controller"] : doc, JsonPath{gains_source, is_gains ? "/controller" : ""});
      controller = load_controller_document(doc, gains_source, at, &gains);
    }
    ScenarioSpec spec;
    if (r.scenario_json) {
      spec = load_scenario(parse(*r.scenario_json, scenario_source), scenario_source);
    } else if (gains && !gains->scenario.empty()) {
      spec = embedded_scenario_named(gains->scenario, scenario_source);
    } else {
      throw OpenError(SPTUNE_ERROR_ARGUMENT,
                      gains_source + ": names no scenario; pass the scenario it was designed on as scenario_json");
    }
    if (!r.gains_json) {
      if (!spec.controller) throw OpenError(SPTUNE_ERROR_FORMAT, scenario_source + ": names no controller, and no gains were given");
      controller = *spec.controller;
      at = JsonPath{scenario_source, "/controller"};
      check_controller_type(nlohmann::json{{"type", controller.type}}, at);
    }
    if (gains) {
      const GainsScenarioComparison cmp = compare_gains_to_scenario(*gains, spec);
      if (cmp.match == GainsScenarioMatch::other_platform)
        throw OpenError(SPTUNE_ERROR_OTHER_PLATFORM,
                        gains_source + ": " + gains_mismatch_message(*gains, cmp, spec, scenario_source));
      if (cmp.match == GainsScenarioMatch::other_scenario && !r.allow_other_scenario)
        throw OpenError(SPTUNE_ERROR_OTHER_SCENARIO, gains_source + ": " +
                                                         gains_mismatch_message(*gains, cmp, spec, scenario_source) +
                                                         " (allow_other_scenario accepts it)");
    }
    PreparedScenario prepared = prepare_scenario(spec, scenario_source);
    if (r.case_name && !prepared.find(*r.case_name)) {
      try {
        (void)prepared.at(*r.case_name, "case_name");  // the message, with a suggestion
      } catch (const InputError& e) {
        throw OpenError(SPTUNE_ERROR_ARGUMENT, e.what());
      }
    }
    const PreparedCase& c = r.case_name ? *prepared.find(*r.case_name) : prepared.cases.front();
    const SimOptions& options = c.options;
    nominal_ = std::make_unique<const Platform>(prepared.nominal);
    law_ = make_controller(controller, *nominal_, at);
    estimator_ = std::make_unique<StateEstimator>(options.measurement, *nominal_, options.sample_period,
                                                  law_->uses_measured_pose());
    type_ = controller.type;
    mode_ = std::string(enum_name(options.measurement.mode));
    sample_period_ = options.sample_period;
    computation_delay_ = covered_computation_delay(spec, options.computation_delay);
    kind_ = estimator_->ideal() ? SPTUNE_MEASURE_POSE : SPTUNE_MEASURE_LEGS;
    in_.ts = sample_period_;
    in_.seed = r.seed;
  } catch (const InputError& e) {
    throw OpenError(SPTUNE_ERROR_FORMAT, e.what());
  }
}

ControllerRuntime::~ControllerRuntime() = default;

sptune_status ControllerRuntime::fail(sptune_status status, const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  std::vsnprintf(message_.data(), message_.size(), format, args);
  va_end(args);
  return status;
}

void ControllerRuntime::reset(const double* start_pose) noexcept {
  started_ = false;
  needs_reset_ = false;
  out_ = ControllerOutput{};  // as a new simulation starts
  if (start_pose)
    start_pose_ = vec6(start_pose);
  else
    start_pose_.reset();
  message_[0] = '\0';
}

sptune_status ControllerRuntime::step(double t, const sptune_reference& ref, const sptune_measurement& m,
                                      sptune_output& output) noexcept {
  if (needs_reset_) return fail(SPTUNE_ERROR_STATE, "a step failed before: reset the controller first");
  if (!std::isfinite(t)) return fail(SPTUNE_ERROR_ARGUMENT, "the sample time is not finite");
  if (!finite(ref.pose, 6) || !finite(ref.rate, 6) || !finite(ref.acc, 6))
    return fail(SPTUNE_ERROR_ARGUMENT, "the reference is not finite");
  const int given = c_enum_value(m.kind);
  if (given != static_cast<int>(kind_))
    return fail(SPTUNE_ERROR_MEASUREMENT, "measurement mode \"%s\" takes %s, not %s", mode_.c_str(),
                kind_ == SPTUNE_MEASURE_POSE ? "the pose and its rate (SPTUNE_MEASURE_POSE)"
                                             : "the leg lengths (SPTUNE_MEASURE_LEGS)",
                given == SPTUNE_MEASURE_POSE ? "a pose" : given == SPTUNE_MEASURE_LEGS ? "leg lengths" : "an unknown kind");
  const bool pose_kind = kind_ == SPTUNE_MEASURE_POSE;
  if (pose_kind ? !(finite(m.pose, 6) && finite(m.rate, 6)) : !finite(m.legs, 6))
    return fail(SPTUNE_ERROR_MEASUREMENT, "the measured %s not finite", pose_kind ? "pose or rate is" : "leg lengths are");
  const bool first = !started_;
  in_.t = t;
  in_.ref.pose = vec6(ref.pose);
  in_.ref.rate = vec6(ref.rate);
  in_.ref.acc = vec6(ref.acc);
  if (law_->uses_joint_reference()) set_joint_reference(*nominal_, in_.ref, reference_kinematics_, in_);
  if (pose_kind) {
    estimator_->from_pose(vec6(m.pose), vec6(m.rate), in_);
  } else if (!estimator_->from_legs(vec6(m.legs), first, start_pose_.value_or(in_.ref.pose), in_)) {
    needs_reset_ = true;
    const FkResult& f = estimator_->last_failure();
    const std::string_view status = to_string(f.status);
    return fail(SPTUNE_ERROR_ESTIMATE, "the pose estimate from the leg lengths failed (%.*s, residual %g m)",
                static_cast<int>(status.size()), status.data(), f.residual);
  }
  ControlStatus cs = ControlStatus::ok;
  if (first) cs = law_->reset(in_);
  if (cs == ControlStatus::ok) cs = law_->compute(in_, out_);
  if (cs != ControlStatus::ok) {
    needs_reset_ = true;
    const std::string_view what = to_string(cs);
    return fail(cs == ControlStatus::singular_jacobian ? SPTUNE_ERROR_SINGULAR : SPTUNE_ERROR_CONTROLLER,
                "the control law failed at t = %g s: %.*s", t, static_cast<int>(what.size()), what.data());
  }
  started_ = true;
  message_[0] = '\0';
  std::memcpy(output.forces, out_.forces.data(), sizeof output.forces);
  std::memcpy(output.sliding, out_.sliding.data(), sizeof output.sliding);
  output.has_sliding = out_.has_sliding ? 1 : 0;
  std::memcpy(output.pose_estimate, in_.pose.data(), sizeof output.pose_estimate);
  return SPTUNE_OK;
}

}  // namespace sptune::runtime
