#pragma once
// The limits every SISO benchmark run shares (the Choi and pendulum loops):
// throws InputError naming the field.
#include "lib/config/input_error.hpp"

namespace sptune::siso {

inline void check_sampled_run(double sample_period, double horizon, double rk4_max_step, double divergence_limit) {
  if (!(sample_period > 0.0) || !(sample_period <= 0.1)) throw InputError("ts", "must be in (0, 0.1] s");
  if (!(horizon > 0.0) || !(horizon <= 1000.0)) throw InputError("horizon", "must be in (0, 1000] s");
  if (horizon / sample_period > 1e8) throw InputError("ts", "more than 1e8 samples over the horizon");
  if (!(rk4_max_step > 0.0)) throw InputError("rk4_max_step", "must be > 0");
  if (!(divergence_limit > 0.0)) throw InputError("divergence_limit", "must be > 0");
}

}  // namespace sptune::siso
