#include "lib/control/joint_ismc.hpp"

#include <Eigen/LU>

#include "lib/control/task_space_law.hpp"
#include "lib/model/friction.hpp"

namespace sptune {

void JointIsmc::do_reset(const ControllerInput& in) {
  e0_ = in.legs_ref - in.legs;
  ed0_ = in.leg_rates_ref - in.leg_rates;
  int_ed_.setZero();
  int_nominal_.setZero();
}

ControlStatus JointIsmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.legs_ref - in.legs;
  const Vec6 ed = in.leg_rates_ref - in.leg_rates;
  const Vec6 s = p_.gs1.value.cwiseProduct(e - e0_ - int_ed_) + p_.gs2.value.cwiseProduct(ed - ed0_ + int_nominal_);
  if (compute_dynamics(nominal_, in.pose, in.rate, d_) != DynamicsStatus::ok) return ControlStatus::model_failure;
  const Vec6 qdd = in.leg_acc_ref + p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed);
  const Eigen::PartialPivLU<Mat6> lu(d_.kin.jacobian);
  if (!(std::abs(lu.determinant()) > 1e-10)) return ControlStatus::singular_jacobian;
  const Vec6 acc = lu.solve(qdd - leg_bias_accelerations(d_.kin, in.pose, in.rate));
  const Vec6 force = d_.mass * acc + d_.coriolis + d_.gravity;
  if (auto st = task_to_leg_forces(d_, force, out.forces); st != ControlStatus::ok) return st;
  out.forces += p_.k.value.cwiseProduct(s) / (s.norm() + p_.phi);
  if (compensates_) out.forces += friction_forces(compensation_, in.leg_rates);
  int_ed_ += in.ts * ed;
  int_nominal_ += in.ts * (p_.kp.value.cwiseProduct(e) + p_.kd.value.cwiseProduct(ed));
  out.sliding = s;
  out.has_sliding = true;
  return ControlStatus::ok;
}

}  // namespace sptune
