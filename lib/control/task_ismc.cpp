#include "lib/control/task_ismc.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

void TaskIsmc::do_reset(const ControllerInput& in) {
  e0_ = in.ref.pose - in.pose;
  ed0_ = in.ref.rate - in.rate;
  integral_.setZero();
}

ControlStatus TaskIsmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.ref.pose - in.pose;
  const Vec6 ed = in.ref.rate - in.rate;
  const Vec6& g1 = p_.g1.value;
  const Vec6 s = g1.cwiseProduct(e - e0_) + (ed - ed0_) + integral_;
  const Vec6 acc = in.ref.acc + p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed);
  Vec6 force;
  if (auto st = computed_torque(nominal_, in, acc, d_, force); st != ControlStatus::ok) return st;
  force += p_.k.value.cwiseProduct(s) / (s.norm() + p_.phi);
  integral_ += in.ts * (-g1.cwiseProduct(ed) + p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed));
  out.sliding = s;
  out.has_sliding = true;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
