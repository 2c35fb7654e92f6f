#pragma once
// The joint-space reference of a task-space one, as every loop that runs a
// controller computes it (the simulator and the controller runtime).
#include "lib/control/controller.hpp"
#include "lib/model/leg_kinematics.hpp"

namespace sptune {

// q_d = q(X_d), qdot_d = J Xdot_d, qdd_d = J Xdd_d + Jdot Xdot_d into
// in.legs_ref, in.leg_rates_ref, in.leg_acc_ref; `k` is scratch.
void set_joint_reference(const Platform& geometry, const Reference& ref, LegKinematics& k, ControllerInput& in);

}  // namespace sptune
