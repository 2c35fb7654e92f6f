#pragma once
// The ideal sliding motion of the SISO ISMC: the plant driven by the
// equivalent control that keeps s' = 0 exactly (thesis (6.5)-(6.9)),
//   G [dA x + (B + dB)(u + h) - B u0] = 0,  u0 = -K x
//   => u_eq = (G B u0 - G dA x) / (G (B + dB)) - h,
//   x' = (A + dA) x + (B + dB)(u_eq + h).
// This is the continuous-time limit the sampled ISMC approaches as Ts -> 0;
// tests compare the two. Derivation in docs/siso-lmi.md.
#include <vector>

#include "lib/siso/choi_plant.hpp"

namespace sptune::siso {

// NaN when G (B + dB) = 0 (no equivalent control).
Vec3 ideal_sliding_derivative(const ChoiPlant& plant, const Row3& K, const Row3& G, double t, const Vec3& x);

// x at t = 0, dt, 2 dt, ... up to horizon, integrated by CVODE at `rtol`.
// Throws std::runtime_error when G (B + dB) vanishes on the way or CVODE fails.
std::vector<Vec3> ideal_sliding_trajectory(const Row3& K, const Row3& G, double dt, double horizon,
                                           double rtol = 1e-10);

}  // namespace sptune::siso
