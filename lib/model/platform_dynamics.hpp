#pragma once
// Task-space rigid-body dynamics of the 6-UPS platform with two-part legs,
// in Euler-rate coordinates (docs/model.md):
//   M(X) Xdd + Cv(X, Xd) + G(X) = J^T f_net.
// Every body (platform + payload, 6 cylinders, 6 pistons) contributes through
// its velocity Jacobians: M = sum m Jv^T Jv + Jw^T I Jw, Cv = the same
// Jacobians applied to the bodies' velocity-product ("bias") accelerations,
// G = sum m g Jv^T e_z.
#include <Eigen/Cholesky>
#include <string_view>

#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"

namespace sptune {

enum class DynamicsStatus { ok, degenerate_leg, singular_mass, non_finite };
std::string_view to_string(DynamicsStatus s);

// Per-thread scratch and results; fixed size, no allocation.
struct DynamicsData {
  LegKinematics kin;
  Vec6 leg_rates = Vec6::Zero();  // qdot = J Xd
  Vec3 omega = Vec3::Zero();      // platform angular velocity, base frame
  Mat6 mass = Mat6::Zero();       // M(X)
  Vec6 coriolis = Vec6::Zero();   // Cv = C(X, Xd) Xd
  Vec6 gravity = Vec6::Zero();    // G(X)
  Eigen::LDLT<Mat6> mass_ldlt;
};

// Fills kin, leg_rates, omega, M, Cv, G (and factorises M).
DynamicsStatus compute_dynamics(const Platform& platform, const Vec6& pose, const Vec6& rate, DynamicsData& d);

// Xdd = M^-1 (J^T f_net - Cv - G); f_net are the leg forces acting on the
// platform (command after actuator effects, minus friction and disturbance).
DynamicsStatus forward_dynamics(const Platform& platform, const Vec6& pose, const Vec6& rate, const Vec6& net_forces,
                                DynamicsData& d, Vec6& acceleration);

// Leg forces that hold the platform still at `pose`: J^T f = G.
// Requires compute_dynamics() on the same pose; false when J is singular.
bool static_leg_forces(const DynamicsData& d, Vec6& forces);

// Energies of the whole mechanism (T from M, V from the bodies' CG heights).
double kinetic_energy(const DynamicsData& d, const Vec6& rate);
double potential_energy(const Platform& platform, const Vec6& pose);

}  // namespace sptune
