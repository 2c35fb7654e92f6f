#pragma once
// One closed-loop run of the neuro-fuzzy benchmark (thesis 7.6): the
// controller sampled at Ts with zero-order hold, the plant (7.27) integrated
// between samples by the project's fixed-step RK4, metrics at the samples.
#include <string>
#include <vector>

#include "lib/siso/pendulum_sliding_control.hpp"

namespace sptune::siso {

struct PendulumSimOptions {
  double sample_period = 1e-3;
  double horizon = 10.0;
  Vec2 x0 = Vec2(0.5, 0.0);
  PendulumReference reference;
  bool uncertain = true;
  double rk4_max_step = 1e-4;
  double transient = 1.0;          // metrics "after the transient" start here, s
  double chattering_window = 1.0;  // the chattering index is taken over the last window, s
  double divergence_limit = 1e3;
  bool record = false;
  void validate() const;  // throws InputError naming the field
};

struct PendulumMetrics {
  double ise = 0;                // int e^2 dt (trapezoidal)
  double max_abs_e_after = 0;    // max |e| for t >= transient
  double rms_e_after = 0;
  double tv_u = 0;               // sum |u_k - u_k-1| over the run
  double chattering = 0;         // sum |u_k - u_k-1| over the last window / window, 1/s
  double max_abs_u = 0;
  double max_abs_s_after = 0;
  bool diverged = false;
  std::string failure;
};

struct PendulumTrace {
  std::vector<double> t, x1, x2, xd, e, s, u, u_f, u_nn;
};

struct PendulumRun {
  PendulumMetrics metrics;
  PendulumTrace trace;  // filled when options.record
};

PendulumRun simulate_pendulum(const PendulumControlParams& params, const PendulumSimOptions& options);

}  // namespace sptune::siso
