#pragma once
// The model-based part shared by the task-space laws: computed-torque
// generalised force on the nominal model, and its mapping to leg forces.
#include "lib/control/controller.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

// F = M_N(X) a_des + Cv_N(X, Xd) + G_N(X) at the measured state; fills `d`.
ControlStatus computed_torque(const Platform& nominal, const ControllerInput& in, const Vec6& acc_desired,
                              DynamicsData& d, Vec6& force);

// The task-space sliding laws' common part ((5.4), (5.7)): s = Lambda e + de/dt
// and the equivalent control F = M_N (Xdd_d + Lambda de/dt) + Cv_N + G_N at
// the measured state; fills `d`.
ControlStatus sliding_equivalent_control(const Platform& nominal, const ControllerInput& in, const Vec6& lambda,
                                         DynamicsData& d, Vec6& s, Vec6& force);

// Leg forces f with J^T f = F, J of `d` (no explicit inverse).
ControlStatus task_to_leg_forces(const DynamicsData& d, const Vec6& force, Vec6& leg_forces);

// Componentwise sat(x) = clamp(x, -1, 1).
inline Vec6 saturate_unit(const Vec6& x) { return x.cwiseMax(-1.0).cwiseMin(1.0); }

}  // namespace sptune
