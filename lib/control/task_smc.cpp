#include "lib/control/task_smc.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

ControlStatus TaskSmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  Vec6 s, force;
  if (auto st = sliding_equivalent_control(nominal_, in, p_.lambda.value, d_, s, force); st != ControlStatus::ok)
    return st;
  force += p_.k.value.cwiseProduct(saturate_unit(s.cwiseQuotient(p_.psi.value)));
  out.sliding = s;
  out.has_sliding = true;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
