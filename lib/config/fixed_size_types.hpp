#pragma once
// Fixed-size Eigen types used throughout the core, from the config structs
// up: nothing in the hot path allocates.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace sptune {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

}  // namespace sptune
