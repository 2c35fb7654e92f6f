#include "lib/siso/siso_simulation.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "lib/config/input_error.hpp"
#include "lib/sim/cvode_integrator.hpp"
#include "lib/sim/rk4_integrator.hpp"
#include "lib/siso/held_input_plant.hpp"
#include "lib/siso/sampled_run_check.hpp"

namespace sptune::siso {

namespace {

std::unique_ptr<PlantIntegrator> make_integrator(const SisoSimOptions& o) {
  if (o.integrator == SisoIntegrator::rk4) return std::make_unique<FixedStepRk4<3>>(o.rk4_max_step);
  CvodeOptions c;
  c.rtol = o.cvode_rtol;
  c.atol = o.cvode_rtol * 1e-2;
  return std::make_unique<CvodeIntegrator>(3, c);
}

}  // namespace

void SisoSimOptions::validate() const {
  check_sampled_run(sample_period, horizon, rk4_max_step, divergence_limit);
  if (!(cvode_rtol > 0.0)) throw InputError("cvode_rtol", "must be > 0");
}

SisoRun simulate_siso(const SisoIsmcParams& params, const SisoSimOptions& o) {
  o.validate();
  const ChoiPlant plant{o.uncertain};
  HeldInputPlant<ChoiPlant, 3> ode(plant);
  auto integrator = make_integrator(o);
  SisoIsmc controller(params, o.sample_period);

  const double ts = o.sample_period;
  const long steps = std::lround(o.horizon / ts);
  Vec3 x = ChoiPlant::x0();
  controller.reset(x);

  SisoRun run;
  SisoMetrics& m = run.metrics;
  double prev_sq = 0, prev_abs = 0, prev_u = 0;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * ts;
    const SisoIsmc::Output c = controller.compute(x);
    const double sq = x.squaredNorm(), ab = x.lpNorm<1>();
    if (k > 0) {
      m.ise += 0.5 * ts * (sq + prev_sq);
      m.iae += 0.5 * ts * (ab + prev_abs);
      m.tv_u += std::abs(c.u - prev_u);
    }
    prev_sq = sq;
    prev_abs = ab;
    prev_u = c.u;
    if (t >= 1.0 - 1e-12) m.max_abs_x_after_1s = std::max(m.max_abs_x_after_1s, x.cwiseAbs().maxCoeff());
    m.c_s += std::abs(c.s);
    m.max_abs_s = std::max(m.max_abs_s, std::abs(c.s));
    m.max_abs_u = std::max(m.max_abs_u, std::abs(c.u));
    if (params.switching && std::abs(params.G(2)) > ChoiPlant::p3_max * std::abs(params.G(1)))
      m.max_rho_bound = std::max(m.max_rho_bound, SisoIsmc::bound_gain(params.G, x, c.u0, params.eta));
    if (o.record) {
      run.trace.t.push_back(t);
      run.trace.x.push_back(x);
      run.trace.s.push_back(c.s);
      run.trace.u.push_back(c.u);
    }
    m.stop_time = t;
    if (k == steps) break;

    ode.hold(c.u);
    integrator->reset(ode, t, x.data(), (k + 1) * ts);
    const bool ok = integrator->advance((k + 1) * ts, x.data());
    if (!ok || !x.allFinite() || x.cwiseAbs().maxCoeff() > o.divergence_limit) {
      m.diverged = true;
      m.failure = ok ? "state left |x_i| <= " + std::to_string(o.divergence_limit) : integrator->last_error();
      m.stop_time = (k + 1) * ts;
      break;
    }
  }
  m.sum_abs_s_ts = m.c_s * ts;
  if (m.diverged) {
    const double inf = std::numeric_limits<double>::infinity();
    m.ise = m.iae = m.max_abs_x_after_1s = m.c_s = m.sum_abs_s_ts = m.tv_u = inf;
  }
  return run;
}

}  // namespace sptune::siso
