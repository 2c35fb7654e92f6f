#pragma once
// One closed-loop run of the SISO ISMC benchmark: the controller sampled at
// Ts with zero-order hold, the plant integrated between samples by the
// project's fixed-step RK4 (or CVODE, for checks), metrics accumulated on
// the fly at the samples.
#include <string>
#include <vector>

#include "lib/siso/siso_ismc.hpp"

namespace sptune::siso {

enum class SisoIntegrator { rk4, cvode };

struct SisoSimOptions {
  double sample_period = 1e-3;  // Ts
  double horizon = 5.0;
  bool uncertain = true;
  SisoIntegrator integrator = SisoIntegrator::rk4;
  double rk4_max_step = 1e-4;
  double cvode_rtol = 1e-10;
  double divergence_limit = 1e3;  // |x_i| above this stops the run as diverged
  bool record = false;            // keep the sampled trace
  void validate() const;          // throws InputError naming the field
};

// Integrals by the trapezoidal rule over the samples; sums over samples.
struct SisoMetrics {
  double ise = 0;                 // int sum_i x_i^2 dt
  double iae = 0;                 // int sum_i |x_i| dt
  double max_abs_x_after_1s = 0;  // max_i,k |x_i(t_k)|, t_k >= 1 s
  double c_s = 0;                 // sum_k |s_k|  (thesis (6.12))
  double sum_abs_s_ts = 0;        // sum_k |s_k| Ts
  double max_abs_s = 0;
  double tv_u = 0;                // sum_k |u_k - u_{k-1}|
  double max_abs_u = 0;
  double max_rho_bound = 0;       // largest bound-based gain (6.21) met on the way
  bool diverged = false;
  double stop_time = 0;           // horizon, or when it diverged
  std::string failure;            // why it stopped early
};

struct SisoTrace {
  std::vector<double> t, s, u;
  std::vector<Vec3> x;
};

struct SisoRun {
  SisoMetrics metrics;
  SisoTrace trace;  // filled when options.record
};

SisoRun simulate_siso(const SisoIsmcParams& params, const SisoSimOptions& options);

}  // namespace sptune::siso
