#include "lib/siso/pendulum_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/config/input_error.hpp"
#include "lib/sim/rk4_integrator.hpp"
#include "lib/siso/held_input_plant.hpp"
#include "lib/siso/sampled_run_check.hpp"

namespace sptune::siso {

void PendulumSimOptions::validate() const {
  check_sampled_run(sample_period, horizon, rk4_max_step, divergence_limit);
  if (!x0.allFinite()) throw InputError("x0", "must be finite");
  if (!std::isfinite(reference.amplitude) || !std::isfinite(reference.omega))
    throw InputError("reference", "amplitude and omega must be finite");
  if (!(transient >= 0.0) || !(transient < horizon)) throw InputError("transient", "must be in [0, horizon)");
  if (!(chattering_window > 0.0) || !(chattering_window <= horizon))
    throw InputError("chattering_window", "must be in (0, horizon]");
}

PendulumRun simulate_pendulum(const PendulumControlParams& params, const PendulumSimOptions& o) {
  o.validate();
  const PendulumPlant plant{o.uncertain};
  HeldInputPlant<PendulumPlant, 2> ode(plant);
  FixedStepRk4<2> integrator(o.rk4_max_step);
  PendulumSlidingControl controller(params, o.sample_period);

  const double ts = o.sample_period;
  const long steps = std::lround(o.horizon / ts);
  const long window_start = steps - std::lround(o.chattering_window / ts);
  Vec2 x = o.x0;

  PendulumRun run;
  PendulumMetrics& m = run.metrics;
  double prev_e2 = 0, prev_u = 0, sum_e2_after = 0, tv_window = 0;
  long n_after = 0;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * ts;
    const Eigen::Vector3d ref = o.reference.at(t);
    const PendulumSlidingControl::Output c = controller.compute(x, ref);
    const double e = ref(0) - x(0), e2 = e * e;
    if (k > 0) {
      m.ise += 0.5 * ts * (e2 + prev_e2);
      const double du = std::abs(c.u - prev_u);
      m.tv_u += du;
      if (k > window_start) tv_window += du;
    }
    prev_e2 = e2;
    prev_u = c.u;
    if (t >= o.transient - 1e-12) {
      m.max_abs_e_after = std::max(m.max_abs_e_after, std::abs(e));
      m.max_abs_s_after = std::max(m.max_abs_s_after, std::abs(c.s));
      sum_e2_after += e2;
      ++n_after;
    }
    m.max_abs_u = std::max(m.max_abs_u, std::abs(c.u));
    if (o.record) {
      auto& tr = run.trace;
      tr.t.push_back(t);
      tr.x1.push_back(x(0));
      tr.x2.push_back(x(1));
      tr.xd.push_back(ref(0));
      tr.e.push_back(e);
      tr.s.push_back(c.s);
      tr.u.push_back(c.u);
      tr.u_f.push_back(c.u_f);
      tr.u_nn.push_back(c.u_nn);
    }
    if (k == steps) break;

    ode.hold(c.u);
    integrator.reset(ode, t, x.data(), (k + 1) * ts);
    const bool ok = integrator.advance((k + 1) * ts, x.data());
    if (!ok || !x.allFinite() || x.cwiseAbs().maxCoeff() > o.divergence_limit || !std::isfinite(c.u)) {
      m.diverged = true;
      m.failure = "state left |x_i| <= " + std::to_string(o.divergence_limit) + " at t = " + std::to_string(t);
      break;
    }
  }
  m.rms_e_after = n_after > 0 ? std::sqrt(sum_e2_after / static_cast<double>(n_after)) : 0.0;
  m.chattering = tv_window / o.chattering_window;
  if (m.diverged) {
    const double inf = std::numeric_limits<double>::infinity();
    m.ise = m.max_abs_e_after = m.rms_e_after = m.tv_u = m.chattering = inf;
  }
  return run;
}

}  // namespace sptune::siso
