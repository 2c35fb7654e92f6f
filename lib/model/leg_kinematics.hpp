#pragma once
// Inverse kinematics of the 6-UPS platform: leg vectors, lengths (thesis (3.3)),
// unit vectors and the analytic Jacobian J = dq/dX in Euler-rate coordinates.
#include "lib/model/platform.hpp"
#include "lib/model/types.hpp"

namespace sptune {

// Per-thread scratch/result data for one pose; fixed size, no allocation.
struct LegKinematics {
  Mat3 rotation = Mat3::Identity();  // R(alpha, beta, gamma)
  Mat3 rate_map = Mat3::Identity();  // E: omega = E * Euler rates
  Mat36 rotated = Mat36::Zero();     // R p_i
  Mat36 joints = Mat36::Zero();      // P_i = R p_i + r, base frame
  Mat36 axes = Mat36::Zero();        // a_i = (P_i - b_i) / q_i
  Vec6 lengths = Vec6::Zero();       // q_i
  Mat6 jacobian = Mat6::Zero();      // row i: [a_i^T, ((R p_i) x a_i)^T E]
};

// Fills `out` for `pose`. Returns false when a leg is shorter than 1e-9 m
// (its direction is undefined); `out` is then only partly valid.
bool compute_leg_kinematics(const Platform& platform, const Vec6& pose, LegKinematics& out);

// q(X) alone, thesis (3.3).
Vec6 leg_lengths(const Platform& platform, const Vec6& pose);

// Leg extension rates qdot = J Xdot.
inline Vec6 leg_rates(const LegKinematics& k, const Vec6& pose_rate) { return k.jacobian * pose_rate; }

// Jdot * Xdot: the leg accelerations when Xdd = 0, so qdd = J Xdd + this.
// Requires `k` computed at `pose`.
Vec6 leg_bias_accelerations(const LegKinematics& k, const Vec6& pose, const Vec6& pose_rate);

// 2-norm condition number of J (singular values' ratio); infinity when singular.
double jacobian_condition(const Mat6& jacobian);

}  // namespace sptune
