#include "lib/control/controller.hpp"

#include <cmath>

namespace sptune {
namespace {

// The pose and rate are NaN by design for a controller that does not read them.
bool finite_input(const ControllerInput& in, bool uses_pose) {
  return std::isfinite(in.t) && in.ts > 0.0 && in.ref.pose.allFinite() && in.ref.rate.allFinite() &&
         in.ref.acc.allFinite() && (!uses_pose || (in.pose.allFinite() && in.rate.allFinite())) &&
         in.legs.allFinite() && in.leg_rates.allFinite() && in.legs_ref.allFinite() &&
         in.leg_rates_ref.allFinite() && in.leg_acc_ref.allFinite();
}

}  // namespace

std::string_view to_string(ControlStatus s) {
  switch (s) {
    case ControlStatus::ok: return "ok";
    case ControlStatus::singular_jacobian: return "singular_jacobian";
    case ControlStatus::model_failure: return "model_failure";
    case ControlStatus::non_finite: return "non_finite";
  }
  return "unknown";
}

ControlStatus Controller::reset(const ControllerInput& in) {
  if (!finite_input(in, uses_measured_pose())) return ControlStatus::non_finite;
  do_reset(in);
  return ControlStatus::ok;
}

ControlStatus Controller::compute(const ControllerInput& in, ControllerOutput& out) {
  if (!finite_input(in, uses_measured_pose())) return ControlStatus::non_finite;
  const ControlStatus s = do_compute(in, out);
  if (s != ControlStatus::ok) return s;
  if (!out.forces.allFinite() || (out.has_sliding && !out.sliding.allFinite())) return ControlStatus::non_finite;
  return ControlStatus::ok;
}

}  // namespace sptune
