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
  ArkodeErkOptions options;
  std::vector<double> base, absolute;
  // The change of each state over the last interval: the motion the next
  // interval's change is measured against (see weights).
  std::vector<double> last_motion;
  long restarts = 0, continued = 0, order_sum = 0;
  // Counters of the runs before the last ReInit (which zeroes ARKODE's).
  IntegratorStats carried;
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
    const ArkodeErkOptions& o = self->options;
    for (std::size_t i = 0; i < o.atol_per_state.size(); ++i)
      w[i] = 1.0 / (o.rtol * std::max(std::abs(x[i]), self->last_motion[i]) + o.atol_per_state[i]);
    return 0;
  }

  int order() const { return options.table == ErkTable::dormand_prince ? 5 : 3; }

  // ARKODE's own counters since the last ReInit.
  IntegratorStats counters() const {
    long nfe = 0, nsteps = 0, netf = 0;
    ERKStepGetNumRhsEvals(mem, &nfe);
    ERKStepGetNumSteps(mem, &nsteps);
    ERKStepGetNumErrTestFails(mem, &netf);
    IntegratorStats s;
    s.rhs_evals = nfe;
    s.steps = nsteps;
    s.error_test_failures = netf;
    return s;
  }

  // The open interval is finished: count it.
  void close_interval() {
    if (open) order_sum += order();
    open = false;
  }

  // Every setting, again after a ReInit.
  void configure() {
    ERKStepSetUserData(mem, this);
    ERKStepWFtolerances(mem, &Impl::weights);
    ERKStepSetMaxNumSteps(mem, options.max_steps);
    ERKStepSetTableNum(mem, options.table == ErkTable::dormand_prince ? ARKODE_DORMAND_PRINCE_7_4_5
                                                                      : ARKODE_BOGACKI_SHAMPINE_4_2_3);
    // Failures are reported through advance()'s return value, not printed.
    ERKStepSetErrFile(mem, nullptr);
    // Hermite dense output costs one RHS evaluation at the end of every
    // step, which a restart then throws away; Lagrange's uses none.
    ERKStepSetInterpolantType(mem, options.dense_output ? ARK_INTERP_HERMITE : ARK_INTERP_LAGRANGE);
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
  m.options = options;
  m.last_motion.assign(static_cast<std::size_t>(size), 0.0);
  m.configure();
}

ArkodeErkIntegrator::~ArkodeErkIntegrator() = default;

void ArkodeErkIntegrator::begin_run() {
  Impl& m = *impl_;
  m.learnt_h0 = 0.0;
  std::fill(m.last_motion.begin(), m.last_motion.end(), 0.0);
  // Reset keeps the step controller's error history; a run must not depend
  // on the runs before it, so each starts from a ReInit.
  const IntegratorStats before = m.counters();
  m.carried.rhs_evals += before.rhs_evals;
  m.carried.steps += before.steps;
  m.carried.error_test_failures += before.error_test_failures;
  N_VConst(0.0, m.d);
  ERKStepReInit(m.mem, &Impl::rhs, 0.0, m.d);
  m.configure();
  m.close_interval();  // the last run's last interval
}

void ArkodeErkIntegrator::reset(OdeSystem& system, double t0, const double* y0, double t_stop) {
  Impl& m = *impl_;
  m.system = &system;
  if (m.open) {
    const double* d = N_VGetArrayPointer(m.d);  // the finished interval's change
    for (std::size_t i = 0; i < m.last_motion.size(); ++i) m.last_motion[i] = std::abs(d[i]);
  }
  m.close_interval();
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
  m.order_sum += m.order();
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
  IntegratorStats s = m.counters();
  s.rhs_evals += m.carried.rhs_evals;
  s.steps += m.carried.steps;
  s.error_test_failures += m.carried.error_test_failures;
  s.restarts = m.restarts;
  s.continued = m.continued;
  s.order_sum = m.order_sum;  // intervals finished, as CvodeIntegrator counts them
  return s;
}

}  // namespace sptune
