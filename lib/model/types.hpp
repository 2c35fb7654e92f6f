#pragma once
// Fixed-size Eigen types used throughout the model: nothing in the hot path
// allocates.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace sptune {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

// Index of each pose coordinate in X = [x, y, z, alpha, beta, gamma].
enum Dof : int { kX = 0, kY, kZ, kAlpha, kBeta, kGamma };
inline constexpr const char* kDofNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};

}  // namespace sptune
