#include "lib/control/independent_pid.hpp"

namespace sptune {

ControlStatus IndependentPid::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.legs_ref - in.legs;
  const Vec6 ed = in.leg_rates_ref - in.leg_rates;
  out.forces = p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed) + p_.ki.value.cwiseProduct(integral_);
  out.has_sliding = false;
  integral_ += in.ts * e;  // forward Euler, as a discrete integrator block
  return ControlStatus::ok;
}

}  // namespace sptune
