#pragma once
// The discrete stability margin of a boundary-layer switching law. Near its
// surface K s/(||s|| + phi), or K sat(s/psi), acts as a gain K/phi on s;
// sampled with period Ts and applied d samples late, the loop
//   s_{k+1} = s_k - a s_{k-d},   a = Ts (K/phi) / m,
// is stable only for a < 2 sin(pi / (2 (2d + 1))): 2 without delay, 1 with
// one sample. 1/m is the plant's inverse inertia on the axis or leg the gain
// acts on -- (M^-1)_ii in task space, (J M^-1 J^T)_ii in leg space -- at the
// home pose (docs/simulation.md, "The sampled switching term chatters").
#include <optional>
#include <string>

#include "lib/control/controller_parameters.hpp"
#include "lib/model/platform.hpp"

namespace sptune {

struct SwitchingMargin {
  bool leg_space = false;  // the gain acts on legs (else on task-space axes)
  int axis = 0;            // the axis or leg of the largest loop gain (0-based)
  double loop_gain = 0.0;  // a on that axis
  double limit = 2.0;      // stable below
  std::string width_name;  // the boundary layer's parameter: "phi" or "psi"
  double width = 0.0;      // its value on that axis
  // The width at which that axis' loop gain would reach the limit.
  double width_at_limit() const { return width * loop_gain / limit; }
  bool stable() const { return loop_gain < limit; }
};

// The loop gain limit for a command applied `delay` samples late.
double switching_gain_limit(int delay);

// For the laws with a boundary layer (task_ismc, task_smc, joint_ismc,
// hybrid_sync_smc); nullopt for the others or when M or J is singular at home.
std::optional<SwitchingMargin> switching_margin(const ControllerParameters& params, const Platform& plant,
                                                double sample_period, int delay);

// "beta" or "leg 3": where the largest loop gain is.
std::string switching_axis_name(const SwitchingMargin& m);

// "switching loop gain Ts*K/(phi*m) = 5.3 on beta, stable below 2 (phi > 0.027 would be)"
std::string switching_margin_text(const SwitchingMargin& m);

}  // namespace sptune
