#include "lib/sim/arkode_erk_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "lib/config/input_error.hpp"
#include "lib/sim/sundials_context.hpp"

namespace sptune {

void ArkodeErkOptions::validate(int size) const {
  if (!(rtol > 0.0) || !std::isfinite(rtol)) throw InputError("arkode options: rtol", "must be > 0");
  if (static_cast<int>(atol_per_state.size()) != size)
    throw InputError("arkode options: atol_per_state", "needs one tolerance per state (" + std::to_string(size) + ")");
  for (double a : atol_per_state)
    if (!(a > 0.0) || !std::isfinite(a)) throw InputError("arkode options: atol_per_state", "every entry must be > 0");
  if (max_steps < 1) throw InputError("arkode options: max_steps", "must be >= 1");
}

struct ArkodeErkIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector d = nullptr;  // the change of the state since the restart
  OdeSystem* system = nullptr;
  int order = 0;
  std::vector<double> base, absolute;
  // The tolerances, and the change of each state over the last interval: the
  // motion the next interval's change is measured against (see weights).
  double rtol = 0.0;
  std::vector<double> atol, last_motion;
  long restarts = 0, continued = 0, order_sum = 0;
  long table = 0;  // ARKODE's number of the Butcher table
  long max_steps = 0;
  bool dense_output = true;
  // Counters of the runs before the last ReInit (which zeroes ARKODE's).
  long carried_rhs = 0, carried_steps = 0, carried_failures = 0;
  double interval = 0.0;   // of the current restart, t_stop - t0
  double learnt_h0 = 0.0;  // 0: ARKODE estimates the first step
  bool open = false;

  static int rhs(realtype t, N_Vector dv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const double* x = N_VGetArrayPointer(dv);
    for (std::size_t i = 0; i < self->base.size(); ++i) self->absolute[i] = self->base[i] + x[i];
    return self->system->rhs(t, self->absolute.data(), N_VGetArrayPointer(ydot));
  }

  // Error weights 1 / (rtol max(|d|, |last motion|) + atol): the relative
  // tolerance applies to the motion within a sample, as with CVODE; at a
  // restart d = 0, and judging the first step by atol alone (micrometres and
  // below) would reject every sample-long step, so the motion of the last
  // interval stands in for the one this interval is about to make.
  static int weights(N_Vector dv, N_Vector ewt, void* user) {
    auto* self = static_cast<Impl*>(user);
    const double* x = N_VGetArrayPointer(dv);
    double* w = N_VGetArrayPointer(ewt);
    for (std::size_t i = 0; i < self->atol.size(); ++i)
      w[i] = 1.0 / (self->rtol * std::max(std::abs(x[i]), self->last_motion[i]) + self->atol[i]);
    return 0;
  }

  // Every setting, again after a ReInit.
  void configure() {
    ERKStepSetUserData(mem, this);
    ERKStepWFtolerances(mem, &Impl::weights);
    ERKStepSetMaxNumSteps(mem, max_steps);
    ERKStepSetTableNum(mem, static_cast<ARKODE_ERKTableID>(table));
    // Failures are reported through advance()'s return value, not printed.
    ERKStepSetErrFile(mem, nullptr);
    // Hermite dense output costs one RHS evaluation at the end of every
    // step, which a restart then throws away; Lagrange's uses none.
    ERKStepSetInterpolantType(mem, dense_output ? ARK_INTERP_HERMITE : ARK_INTERP_LAGRANGE);
  }

  ~Impl() {
    if (mem) ERKStepFree(&mem);
    if (d) N_VDestroy(d);
    if (ctx) SUNContext_Free(&ctx);
  }
};

ArkodeErkIntegrator::ArkodeErkIntegrator(int size, const ArkodeErkOptions& options)
    : impl_(std::make_unique<Impl>()), size_(size) {
  if (size < 1) throw std::invalid_argument("ArkodeErkIntegrator: size must be >= 1");
  options.validate(size);
  Impl& m = *impl_;
  m.ctx = make_sundials_context();
  m.base.assign(static_cast<std::size_t>(size), 0.0);
  m.absolute.assign(static_cast<std::size_t>(size), 0.0);
  m.d = N_VNew_Serial(size, m.ctx);
  if (!m.d) throw std::runtime_error("ARKODE allocation failed");
  N_VConst(0.0, m.d);
  m.mem = ERKStepCreate(&Impl::rhs, 0.0, m.d, m.ctx);
  if (!m.mem) throw std::runtime_error("ARKODE allocation failed");
  m.rtol = options.rtol;
  m.atol = options.atol_per_state;
  m.last_motion.assign(static_cast<std::size_t>(size), 0.0);
  m.max_steps = options.max_steps;
  m.dense_output = options.dense_output;
  const bool dp = options.table == ErkTable::dormand_prince;
  m.table = dp ? ARKODE_DORMAND_PRINCE_7_4_5 : ARKODE_BOGACKI_SHAMPINE_4_2_3;
  m.order = dp ? 5 : 3;
  m.configure();
}

ArkodeErkIntegrator::~ArkodeErkIntegrator() = default;

void ArkodeErkIntegrator::begin_run() {
  Impl& m = *impl_;
  m.learnt_h0 = 0.0;
  std::fill(m.last_motion.begin(), m.last_motion.end(), 0.0);
  // Reset keeps the step controller's error history; a run must not depend
  // on the runs before it, so each starts from a ReInit.
  long nfe = 0, nsteps = 0, netf = 0;
  ERKStepGetNumRhsEvals(m.mem, &nfe);
  ERKStepGetNumSteps(m.mem, &nsteps);
  ERKStepGetNumErrTestFails(m.mem, &netf);
  m.carried_rhs += nfe;
  m.carried_steps += nsteps;
  m.carried_failures += netf;
  N_VConst(0.0, m.d);
  ERKStepReInit(m.mem, &Impl::rhs, 0.0, m.d);
  m.configure();
  if (m.open) m.order_sum += m.order;  // the last run's last interval
  m.open = false;
}

void ArkodeErkIntegrator::reset(OdeSystem& system, double t0, const double* y0, double t_stop) {
  Impl& m = *impl_;
  if (m.open) m.order_sum += m.order;
  m.system = &system;
  if (m.open) {
    const double* d = N_VGetArrayPointer(m.d);  // the finished interval's change
    for (std::size_t i = 0; i < m.last_motion.size(); ++i) m.last_motion[i] = std::abs(d[i]);
  }
  std::memcpy(m.base.data(), y0, sizeof(double) * static_cast<std::size_t>(size_));
  N_VConst(0.0, m.d);
  // A one-step method carries nothing over but the step size: Reset keeps
  // every setting and counter and only moves (t, y).
  ERKStepReset(m.mem, t0, m.d);
  ERKStepSetInitStep(m.mem, m.learnt_h0);  // 0: estimate (the first interval of a run)
  ERKStepSetStopTime(m.mem, t_stop);
  m.interval = t_stop - t0;
  ++m.restarts;
  m.open = true;
  error_.clear();
}

void ArkodeErkIntegrator::extend(double t_stop) {
  Impl& m = *impl_;
  m.order_sum += m.order;
  ++m.continued;
  realtype t = 0.0;
  ERKStepGetCurrentTime(m.mem, &t);
  m.interval = t_stop - t;
  ERKStepSetStopTime(m.mem, t_stop);
}

bool ArkodeErkIntegrator::advance(double t_out, double* y) {
  Impl& m = *impl_;
  realtype t = 0.0;
  const int flag = ERKStepEvolve(m.mem, t_out, m.d, &t, ARK_NORMAL);
  const double* d = N_VGetArrayPointer(m.d);
  for (int i = 0; i < size_; ++i) y[i] = m.base[static_cast<std::size_t>(i)] + d[i];
  if (flag < 0) {
    char* name = ERKStepGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    error_ = std::string("ARKODE failed: ") + (name ? name : "unknown flag");
    std::free(name);
    return false;
  }
  // The next interval starts with the step the controller proposes now, at
  // most the interval's length: one step per sample where the motion allows.
  realtype h = 0.0;
  ERKStepGetCurrentStep(m.mem, &h);
  if (h > 0.0) m.learnt_h0 = std::min<double>(h, m.interval);
  return true;
}

IntegratorStats ArkodeErkIntegrator::stats() const {
  const Impl& m = *impl_;
  IntegratorStats s;
  long nfe = 0, nsteps = 0, netf = 0;
  ERKStepGetNumRhsEvals(m.mem, &nfe);
  ERKStepGetNumSteps(m.mem, &nsteps);
  ERKStepGetNumErrTestFails(m.mem, &netf);
  s.rhs_evals = m.carried_rhs + nfe;
  s.steps = m.carried_steps + nsteps;
  s.error_test_failures = m.carried_failures + netf;
  s.restarts = m.restarts;
  s.continued = m.continued;
  s.order_sum = m.order_sum;  // intervals finished, as CvodeIntegrator counts them
  return s;
}

}  // namespace sptune
