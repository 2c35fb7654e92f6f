#pragma once
// Actuator friction, thesis (5.64) with smoothed Coulomb term:
// f_fric,i = viscous * qdot_i + coulomb * tanh(qdot_i / smoothing_velocity).
// tanh keeps the plant right-hand side smooth for the integrator.
#include <cmath>

#include "lib/model/actuator_spec.hpp"
#include "lib/model/types.hpp"

namespace sptune {

inline Vec6 friction_forces(const FrictionSpec& f, const Vec6& leg_rates) {
  Vec6 out;
  for (int i = 0; i < 6; ++i)
    out(i) = f.viscous * leg_rates(i) + f.coulomb * std::tanh(leg_rates(i) / f.smoothing_velocity);
  return out;
}

}  // namespace sptune
