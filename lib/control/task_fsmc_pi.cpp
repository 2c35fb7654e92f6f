#include "lib/control/task_fsmc_pi.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

TaskFsmcPi::TaskFsmcPi(const Params& p, const Platform& nominal)
    : p_(p), nominal_(nominal), switching_(p.switching.compiled, p.s_scale, p.k) {}

ControlStatus TaskFsmcPi::do_compute(const ControllerInput& in, ControllerOutput& out) {
  Vec6 s, force;
  if (auto st = sliding_equivalent_control(nominal_, in, p_.lambda.value, d_, s, force); st != ControlStatus::ok)
    return st;
  force += switching_(s) + p_.ki.value.cwiseProduct(integral_);
  integral_ += in.ts * s;
  out.sliding = s;
  out.has_sliding = true;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
