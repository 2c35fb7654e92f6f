#include "lib/control/task_fsmc.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

TaskFsmc::TaskFsmc(const Params& p, const Platform& nominal)
    : p_(p), nominal_(nominal), switching_(*p.switching.system, p.s_scale, p.k) {}

ControlStatus TaskFsmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.ref.pose - in.pose;
  const Vec6 ed = in.ref.rate - in.rate;
  const Vec6 s = p_.lambda.value.cwiseProduct(e) + ed;
  Vec6 force;
  const Vec6 acc = in.ref.acc + p_.lambda.value.cwiseProduct(ed);
  if (auto st = computed_torque(nominal_, in, acc, d_, force); st != ControlStatus::ok) return st;
  force += switching_(s);
  out.sliding = s;
  out.has_sliding = true;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
