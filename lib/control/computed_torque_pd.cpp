#include "lib/control/computed_torque_pd.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

ControlStatus ComputedTorquePd::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.ref.pose - in.pose;
  const Vec6 ed = in.ref.rate - in.rate;
  const Vec6 acc = in.ref.acc + p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed);
  Vec6 force;
  if (auto st = computed_torque(nominal_, in, acc, d_, force); st != ControlStatus::ok) return st;
  out.has_sliding = false;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
