#include "lib/control/task_space_law.hpp"

#include <Eigen/LU>

namespace sptune {

ControlStatus computed_torque(const Platform& nominal, const ControllerInput& in, const Vec6& acc_desired,
                              DynamicsData& d, Vec6& force) {
  if (compute_dynamics(nominal, in.pose, in.rate, d) != DynamicsStatus::ok) return ControlStatus::model_failure;
  force.noalias() = d.mass * acc_desired;
  force += d.coriolis + d.gravity;
  return ControlStatus::ok;
}

ControlStatus sliding_equivalent_control(const Platform& nominal, const ControllerInput& in, const Vec6& lambda,
                                         DynamicsData& d, Vec6& s, Vec6& force) {
  const Vec6 e = in.ref.pose - in.pose;
  const Vec6 ed = in.ref.rate - in.rate;
  s = lambda.cwiseProduct(e) + ed;
  const Vec6 acc = in.ref.acc + lambda.cwiseProduct(ed);
  return computed_torque(nominal, in, acc, d, force);
}

ControlStatus task_to_leg_forces(const DynamicsData& d, const Vec6& force, Vec6& leg_forces) {
  const Eigen::PartialPivLU<Mat6> lu(d.kin.jacobian.transpose());
  // A (near-)singular J has no meaningful leg forces: stop rather than blow up.
  if (!(std::abs(lu.determinant()) > 1e-10)) return ControlStatus::singular_jacobian;
  leg_forces = lu.solve(force);
  return leg_forces.allFinite() ? ControlStatus::ok : ControlStatus::non_finite;
}

}  // namespace sptune
