#pragma once
// ZYX Euler angles of the pose, R = Rz(gamma) * Ry(beta) * Rx(alpha) (thesis (1.3)).
#include "lib/model/types.hpp"

namespace sptune {

Mat3 rotation_zyx(double alpha, double beta, double gamma);

// E(alpha, beta, gamma) maps Euler-angle rates to the platform's angular
// velocity in the base frame: omega = E * [alpha_dot, beta_dot, gamma_dot].
// Columns: Rz*Ry*e_x, Rz*e_y, e_z.
Mat3 euler_rate_map(double alpha, double beta, double gamma);

// dE/dt * theta_dot: the velocity-product part of the angular acceleration,
// omega_dot = E * theta_dd + euler_rate_map_bias(beta, gamma, theta_dot).
Vec3 euler_rate_map_bias(double beta, double gamma, const Vec3& theta_dot);

}  // namespace sptune
