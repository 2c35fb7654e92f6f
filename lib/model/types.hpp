#pragma once
// The pose coordinates of the model, and the fixed-size Eigen types
// (lib/config/fixed_size_types.hpp) they are held in.
#include "lib/config/fixed_size_types.hpp"

namespace sptune {

// Index of each pose coordinate in X = [x, y, z, alpha, beta, gamma].
enum Dof : int { kX = 0, kY, kZ, kAlpha, kBeta, kGamma };
inline constexpr const char* kDofNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};

}  // namespace sptune
