#include "lib/control/joint_reference.hpp"

namespace sptune {

void set_joint_reference(const Platform& geometry, const Reference& ref, LegKinematics& k, ControllerInput& in) {
  compute_leg_kinematics(geometry, ref.pose, k);
  in.legs_ref = k.lengths;
  in.leg_rates_ref = k.jacobian * ref.rate;
  in.leg_acc_ref = k.jacobian * ref.acc + leg_bias_accelerations(k, ref.pose, ref.rate);
}

}  // namespace sptune
